#include "nhms/fmu/model_description.h"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <set>
#include <sstream>

#include "nhms/fmu/fmu_variables.h"

namespace nhms {
namespace {

// Bumped whenever the variables or their numbering change: an FMU's GUID then changes with it.
constexpr char kVariableLayout[] = "nhms-fmu variables 1";

std::uint64_t Fnv1a64(const std::string& bytes, std::uint64_t hash) {
  for (unsigned char b : bytes) {
    hash ^= b;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string XmlEscaped(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

// Shortest text that reads back to the same double.
std::string Exact(double x) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, x).ptr);
}

// The SI base-unit exponents of each unit the variables use (FMI 2.0 2.2.2), so that an importer
// can check connections; "m3/(s.Pa0.5)" (K_v) has a half exponent, which FMI cannot write.
struct BaseUnit {
  const char* unit;
  const char* exponents;  // the <BaseUnit> attributes
};
constexpr BaseUnit kBaseUnits[] = {
    {"N", "kg=\"1\" m=\"1\" s=\"-2\""},
    {"N.s/m", "kg=\"1\" s=\"-1\""},
    {"N/m", "kg=\"1\" s=\"-2\""},
    {"Pa", "kg=\"1\" m=\"-1\" s=\"-2\""},
    {"V", "kg=\"1\" m=\"2\" s=\"-3\" A=\"-1\""},
    {"kg", "kg=\"1\""},
    {"m", "m=\"1\""},
    {"m/s", "m=\"1\" s=\"-1\""},
    {"m2", "m=\"2\""},
    {"m3", "m=\"3\""},
    {"m3/(s.Pa)", "kg=\"-1\" m=\"4\" s=\"1\""},
    {"rad/s", "s=\"-1\" rad=\"1\""},
};

const char* ExponentsOf(const std::string& unit) {
  for (const BaseUnit& b : kBaseUnits) {
    if (unit == b.unit) return b.exponents;
  }
  return nullptr;
}

const char* CausalityName(FmuVariable::Causality c) {
  switch (c) {
    case FmuVariable::Causality::kInput:
      return "input";
    case FmuVariable::Causality::kOutput:
      return "output";
    case FmuVariable::Causality::kParameter:
      return "parameter";
  }
  return "";
}

}  // namespace

std::string FmuGuid(const std::string& model_text) {
  const std::string keyed = std::string(kVariableLayout) + '\n' + model_text;
  const std::uint64_t high = Fnv1a64(keyed, 0xcbf29ce484222325ULL);
  const std::uint64_t low = Fnv1a64(keyed, high ^ 0x9e3779b97f4a7c15ULL);
  char text[40];
  std::snprintf(text, sizeof text, "{%08x-%04x-%04x-%04x-%012llx}",
                static_cast<unsigned>(high >> 32), static_cast<unsigned>((high >> 16) & 0xffff),
                static_cast<unsigned>(high & 0xffff), static_cast<unsigned>(low >> 48),
                static_cast<unsigned long long>(low & 0xffffffffffffULL));
  return text;
}

std::string ModelDescriptionXml(const Plant& plant, const std::string& model_text, double step_s,
                                double stop_s) {
  const std::vector<FmuVariable> variables = FmuVariables(plant);
  const std::string model_name = plant.model()->names;  // <mujoco model="...">
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<fmiModelDescription fmiVersion=\"2.0\" modelName=\""
    << XmlEscaped(model_name.empty() ? "nhms" : model_name) << "\" guid=\"" << FmuGuid(model_text)
    << "\"\n"
    << "  description=\"nhms plant: MuJoCo load, servo valve, chambers and LuGre friction of "
    << plant.cylinders() << " cylinder(s), RK4 at " << Exact(plant.timestep()) << " s\"\n"
    << "  generationTool=\"nhms-fmu\" variableNamingConvention=\"flat\" "
    << "numberOfEventIndicators=\"0\">\n"
    << "  <CoSimulation modelIdentifier=\"" << kFmuModelIdentifier << "\" "
    << "canHandleVariableCommunicationStepSize=\"true\" canGetAndSetFMUstate=\"true\" "
    << "canSerializeFMUstate=\"true\" canNotUseMemoryManagementFunctions=\"true\" "
    << "canBeInstantiatedOnlyOncePerProcess=\"false\"/>\n";

  std::set<std::string> units;
  for (const FmuVariable& v : variables) {
    if (!v.unit.empty()) units.insert(v.unit);
  }
  x << "  <UnitDefinitions>\n";
  for (const std::string& unit : units) {
    x << "    <Unit name=\"" << XmlEscaped(unit) << "\"";
    if (const char* exponents = ExponentsOf(unit)) {
      x << ">\n      <BaseUnit " << exponents << "/>\n    </Unit>\n";
    } else {
      x << "/>\n";
    }
  }
  x << "  </UnitDefinitions>\n";
  x << "  <LogCategories>\n"
    << "    <Category name=\"logStatusError\" description=\"every refused call and run-time "
    << "fault, with the reason\"/>\n"
    << "  </LogCategories>\n";
  x << "  <DefaultExperiment startTime=\"0\" stopTime=\"" << Exact(stop_s) << "\" stepSize=\""
    << Exact(step_s) << "\"/>\n";

  x << "  <ModelVariables>\n";
  for (const FmuVariable& v : variables) {
    const bool output = v.causality == FmuVariable::Causality::kOutput;
    x << "    <!-- " << v.value_reference + 1 << " -->\n"
      << "    <ScalarVariable name=\"" << XmlEscaped(v.name) << "\" valueReference=\""
      << v.value_reference << "\" description=\"" << XmlEscaped(v.description) << "\" causality=\""
      << CausalityName(v.causality) << "\" variability=\""
      << (v.causality == FmuVariable::Causality::kParameter ? "tunable" : "continuous") << "\""
      << (output ? " initial=\"calculated\"" : "") << ">\n      <Real";
    if (!v.unit.empty()) x << " unit=\"" << XmlEscaped(v.unit) << "\"";
    if (v.causality == FmuVariable::Causality::kParameter) x << " min=\"0\"";
    if (!output) x << " start=\"" << Exact(v.start) << "\"";
    x << "/>\n    </ScalarVariable>\n";
  }
  x << "  </ModelVariables>\n";

  // Outputs are states: no direct feedthrough from the inputs within a step.
  x << "  <ModelStructure>\n    <Outputs>\n";
  for (const FmuVariable& v : variables) {
    if (v.causality == FmuVariable::Causality::kOutput) {
      x << "      <Unknown index=\"" << v.value_reference + 1 << "\" dependencies=\"\"/>\n";
    }
  }
  x << "    </Outputs>\n    <InitialUnknowns>\n";
  for (const FmuVariable& v : variables) {
    if (v.causality == FmuVariable::Causality::kOutput) {
      x << "      <Unknown index=\"" << v.value_reference + 1 << "\"/>\n";
    }
  }
  x << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
  return x.str();
}

}  // namespace nhms
