#include "nhms/datasheet/mjcf_writer.h"

#include <cstdio>
#include <sstream>

namespace nhms {
namespace {

// The joint's values; every other derived value is a custom numeric.
bool IsJointValue(const std::string& name) {
  return name == "mass" || name == "stiffness" || name == "damping" || name == "stroke";
}

// "--" may not appear inside an XML comment.
std::string CommentText(std::string text) {
  for (std::size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at)) {
    text.replace(at, 2, "- -");
  }
  return text;
}

std::string Prefixed(const CylinderDatasheet& c, const std::string& name) {
  return c.name.empty() ? name : c.name + "/" + name;
}

void WriteNumerics(const CylinderDatasheet& c, std::ostream& out) {
  out << "    <!-- Cylinder" << (c.name.empty() ? "" : " " + c.name) << " -->\n";
  for (const DerivedValue& v : c.values) {
    if (IsJointValue(v.name)) continue;
    out << "    <!-- " << CommentText(v.origin) << " -->\n"
        << "    <numeric name=\"" << Prefixed(c, v.name) << "\" data=\"" << MjcfNumber(v.value)
        << "\"/>\n";
  }
}

void WriteBody(const CylinderDatasheet& c, int index, std::ostream& out) {
  const double stroke = c.Value("stroke");
  const std::string joint = c.name.empty() ? "piston" : c.name + "/piston";
  // Side by side along y, 0.2 m apart, so that a viewer shows them apart; nothing collides.
  out << "    <body name=\"" << Prefixed(c, "load") << "\" pos=\"0 " << MjcfNumber(0.2 * index)
      << " 0\">\n";
  for (const DerivedValue& v : c.values) {
    if (IsJointValue(v.name)) {
      out << "      <!-- " << v.name << " " << MjcfNumber(v.value) << ": " << CommentText(v.origin)
          << " -->\n";
    }
  }
  out << "      <joint name=\"" << joint << "\" type=\"slide\" axis=\""
      << (c.vertical ? "0 0 1" : "1 0 0") << "\" stiffness=\"" << MjcfNumber(c.Value("stiffness"))
      << "\" damping=\"" << MjcfNumber(c.Value("damping")) << "\"\n"
      << "             limited=\"true\" range=\"" << MjcfNumber(-stroke) << " "
      << MjcfNumber(stroke) << "\" solreflimit=\"0.002 1\"/>\n"
      << "      <inertial pos=\"0 0 0\" mass=\"" << MjcfNumber(c.Value("mass"))
      << "\" diaginertia=\"0.1 0.1 0.1\"/>\n"
      << "      <geom type=\"box\" size=\"0.05 0.04 0.04\" contype=\"0\" conaffinity=\"0\" "
         "mass=\"0\" rgba=\"0.6 0.6 0.7 1\"/>\n"
      << "    </body>\n";
}

void WriteActuators(const CylinderDatasheet& c, std::ostream& out) {
  const std::string joint = c.name.empty() ? "piston" : c.name + "/piston";
  for (const char* state :
       {"lugre_bristle", "spool_position", "spool_rate", "pressure_a", "pressure_b"}) {
    out << "    <general name=\"" << Prefixed(c, state) << "\" joint=\"" << joint
        << "\" dyntype=\"user\" gainprm=\"0\" ctrllimited=\"false\"/>\n";
  }
}

}  // namespace

std::string MjcfNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string WriteMjcf(const Datasheet& sheet) {
  std::ostringstream out;
  out << "<!--\n  Made by nhms-model from " << CommentText(sheet.source)
      << " (docs/identification.md).\n  Each value says the figure it came from; SI throughout.\n"
         "  The layout is models/nhms.xml's (docs/model.md): MuJoCo steps the load, nhms's\n"
         "  plugins the valve, chambers and LuGre friction, their states held in the five\n"
         "  dyntype=\"user\" actuators of each cylinder.\n-->\n"
      << "<mujoco model=\"" << sheet.model_name << "\">\n"
      << "  <compiler angle=\"radian\"/>\n"
      << "  <!-- RK4 at 0.25 ms (docs/step_size.md); nothing collides; the plugins write their\n"
         "       states' rates, so MuJoCo's actuator stage is off. -->\n"
      << "  <option timestep=\"2.5e-4\" integrator=\"RK4\">\n"
      << "    <flag contact=\"disable\" actuation=\"disable\"/>\n"
      << "  </option>\n\n  <custom>\n";
  for (const CylinderDatasheet& c : sheet.cylinders) WriteNumerics(c, out);
  out << "  </custom>\n\n  <worldbody>\n";
  for (std::size_t i = 0; i < sheet.cylinders.size(); ++i) {
    WriteBody(sheet.cylinders[i], static_cast<int>(i), out);
  }
  out << "  </worldbody>\n\n  <!-- Each cylinder's states: z, x_v, w_v, p_A, p_B. -->\n"
         "  <actuator>\n";
  for (const CylinderDatasheet& c : sheet.cylinders) WriteActuators(c, out);
  out << "  </actuator>\n</mujoco>\n";
  return out.str();
}

}  // namespace nhms
