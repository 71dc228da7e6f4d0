#!/usr/bin/python3
"""Generates src/nhms/control/full_backstepping_law.h, the arithmetic of bs2 (docs/bs2.md).

Adaptive backstepping in five steps (position, velocity, load pressure, flow, spool rate) on the
design model of docs/bs2.md, adaptive to theta = k/M with Krstic's tuning functions. Every
time derivative of a stabilising function is D(alpha) = sum_i dalpha/dx_i f_i(x, theta_hat) +
sum_j dalpha/dr_j r_{j+1}, taken here symbolically; the result is common-subexpression
eliminated and printed as one C++ template on the scalar type.

Debian's python3-sympy (1.11) is the reference: `scripts/generate_bs2_law.py --check` (a ctest)
regenerates into memory and compares with the file kept in the tree.

Usage: scripts/generate_bs2_law.py [--check]
"""
import os
import sys

import sympy as sp
from sympy.printing.cxx import CXX17CodePrinter

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src", "nhms", "control",
                   "full_backstepping_law.h")

# Signals: state (x4, x5 the propagated spool), y_r and its derivatives, the estimate.
x = sp.symbols("x1:6")
r = sp.symbols("r0:6")
th = sp.Symbol("theta_hat")
# Design constants (FullBacksteppingParameters): all > 0.
P = dict((n, sp.Symbol(n, positive=True)) for n in [
    "l1", "l2", "l3", "l4", "l5", "a", "b", "h", "area", "c_l", "k_v", "p_s", "omega", "zeta",
    "eps", "gamma", "c3", "c4", "c5", "u_max"])
p = type("P", (), P)


def flow(x3, x4):
  """Q(x3, x4): the valve's load flow, the sign of x4 smoothed by tanh(x4 / eps)."""
  return p.k_v * x4 * sp.sqrt((p.p_s - sp.tanh(x4 / p.eps) * x3) / 2)


Q = flow(x[2], x[3])
Q_x3, Q_x4 = sp.diff(Q, x[2]), sp.diff(Q, x[3])
# The model with theta_hat; x5' is never needed.
f = [x[1], -th * x[0] - p.a * x[1] + p.b * x[2], p.h * (Q - p.area * x[1] - p.c_l * x[2]), x[4]]


def D(alpha):
  """Time derivative of alpha along the model, theta_hat held."""
  out = sum(sp.diff(alpha, x[i]) * f[i] for i in range(4))
  return out + sum(sp.diff(alpha, r[j]) * r[j + 1] for j in range(5))


# Step 1, 2: position, velocity. c1 = c2 = 1.
z1 = x[0] - r[0]
alpha1 = r[1] - p.l1 * z1
z2 = x[1] - alpha1
w2 = -x[0]                                    # regressor of theta~ in z2'
tau2 = z2 * w2
alpha2 = (-z1 - p.l2 * z2 + th * x[0] + p.a * x[1] + D(alpha1)) / p.b   # desired p_L
# Step 3: load pressure; its input is the flow Q.
z3 = x[2] - alpha2
w3 = x[0] * sp.diff(alpha2, x[1])
tau3 = tau2 + p.c3 * z3 * w3
alpha3 = p.area * x[1] + p.c_l * x[2] + (D(alpha2) + sp.diff(alpha2, th) * p.gamma * tau3 -
                                         p.l3 * z3 - p.b / p.c3 * z2) / p.h    # desired Q
# Step 4: flow error z4 = Q - alpha3; its input is the spool rate x5, through dQ/dx4 > 0.
z4 = Q - alpha3
w4 = x[0] * sp.diff(alpha3, x[1])
tau4 = tau3 + p.c4 * z4 * w4
e4 = p.gamma * w4 * p.c3 * z3 * sp.diff(alpha2, th)
alpha4 = (D(alpha3) + sp.diff(alpha3, th) * p.gamma * tau4 - Q_x3 * f[2] - p.l4 * z4 -
          p.c3 * p.h / p.c4 * z3 + e4) / Q_x4                                  # desired x5
# Step 5: spool rate; its input is the voltage.
z5 = x[4] - alpha4
w5 = x[0] * sp.diff(alpha4, x[1])
tau5 = tau4 + p.c5 * z5 * w5
e5 = p.gamma * w5 * (p.c3 * z3 * sp.diff(alpha2, th) + p.c4 * z4 * sp.diff(alpha3, th))
u = p.u_max * (x[3] + (2 * p.zeta * p.omega * x[4] + D(alpha4) + sp.diff(alpha4, th) * p.gamma *
                       tau5 - p.l5 * z5 - p.c4 / p.c5 * Q_x4 * z4 + e5) / p.omega**2)

# What the controller needs, then what the tests check the derivation with.
law = [("u", u), ("z[0]", z1), ("z[1]", z2), ("z[2]", z3), ("z[3]", z4), ("z[4]", z5),
       ("theta_rate", p.gamma * tau5), ("alpha[0]", alpha1), ("alpha[1]", alpha2),
       ("alpha[2]", alpha3), ("alpha[3]", alpha4)]
derivatives = [("d_alpha[%d]" % k, D(a)) for k, a in enumerate([alpha1, alpha2, alpha3, alpha4])]
derivatives += [("dtheta_alpha[%d]" % k, sp.diff(a, th))
                for k, a in enumerate([alpha1, alpha2, alpha3, alpha4])]

SIGNALS = set(x) | set(r) | {th}
NAMES = dict([(s, "x[%d]" % i) for i, s in enumerate(x)] + [(s, "r[%d]" % i) for i, s in
             enumerate(r)] + [(th, "theta_hat")] + [(s, "p." + n) for n, s in P.items()])


class Printer(CXX17CodePrinter):
  def _print_Symbol(self, s):
    return NAMES.get(s, s.name)

  def _print_Pow(self, e):
    # Integer and half-integer powers as products of the base or of sqrt(base): each factor
    # is one counted multiplication, as a hand-written law would have it.
    base, n = e.base, e.exp
    if n.is_Integer:
      factor, m = self.parenthesize(base, 100), int(n)
    elif n.is_Rational and n.q == 2:
      factor, m = "sqrt(%s)" % self._print(base), int(n.p)
    else:
      raise ValueError("unexpected power %s" % e)
    if m == 0 or abs(m) > 8:
      raise ValueError("unexpected power %s" % e)
    prod = "*".join([factor] * abs(m))
    return ("(%s)" % prod if abs(m) > 1 else prod) if m > 0 else "1.0 / (%s)" % prod

  def _print_tanh(self, e):   # unqualified: found by ADL for the counting scalar
    return "tanh(%s)" % self._print(e.args[0])

  def _print_Function(self, e):
    return "%s(%s)" % (e.func.__name__, ", ".join(self._print(a) for a in e.args))

  def _print_Rational(self, e):
    return "%d.0 / %d.0" % (e.p, e.q)

  def _print_Integer(self, e):
    return "%d.0" % e.p


def emit(outputs, name, kind):
  """One function: each CSE intermediate is a double when it holds constants only."""
  printer = Printer()
  subs, reduced = sp.cse([e for _, e in outputs], symbols=sp.numbered_symbols("t"),
                         optimizations="basic", order="none")
  lines, constant = [], set()
  for s, e in subs:
    is_constant = not (e.free_symbols & SIGNALS) and all(
        v in constant or v in P.values() for v in e.free_symbols)
    if is_constant:
      constant.add(s)
    NAMES[s] = s.name
    lines.append("  const %s %s = %s;" % ("double" if is_constant else "S", s.name,
                                          printer.doprint(e)))
  for (target, _), e in zip(outputs, reduced):
    lines.append("  out.%s = %s;" % (target, printer.doprint(e)))
  return """
template <typename S>
%s<S> %s(const FullBacksteppingParameters& p, const S (&x)[5], const S (&r)[6],
    const S& theta_hat) {
  using std::sqrt;
  using std::tanh;
  %s<S> out;
%s
  return out;
}
""" % (kind, name, kind, "\n".join(lines))


HEADER = """#pragma once
// GENERATED by scripts/generate_bs2_law.py from the derivation in docs/bs2.md; do not edit.
// Regenerate: scripts/generate_bs2_law.py (ctest bs2_law_generated checks it is current).
//
// x = [y, v, p_L, x_v, w_v] (x4, x5 the propagated spool), r = y_r and its derivatives
// d^j y_r / dt^j, j = 0..5. Intermediates of constants only are double: a compiler folds them,
// and the op count (op_count.h) does not see them.

#include <cmath>

#include "nhms/control/full_backstepping_parameters.h"

namespace nhms {
"""


def generate():
  return (HEADER + emit(law, "FullBacksteppingLaw", "FullBacksteppingTerms") +
          emit(derivatives, "FullBacksteppingDerivatives", "FullBacksteppingDerivativeTerms") +
          "\n}  // namespace nhms\n")


def main():
  code = generate()
  if "--check" in sys.argv[1:]:
    with open(OUT) as kept:
      if kept.read() != code:
        sys.exit("full_backstepping_law.h differs from what scripts/generate_bs2_law.py "
                 "generates: regenerate it")
    print("full_backstepping_law.h is current")
    return
  with open(OUT, "w") as out:
    out.write(code)
  print("wrote", os.path.normpath(OUT))


if __name__ == "__main__":
  main()
