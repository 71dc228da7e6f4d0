#include "nhms/identification/fitted_model.h"

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);  // 9 digits: far below any interval
  return text;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the model");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Replaces attribute `attribute`'s value in the first tag matching `tag` (a regex for the tag's
// text up to the attribute) and appends a comment after that tag. False if there is none.
bool ReplaceAttribute(std::string& text, const std::string& tag_pattern,
                      const std::string& attribute, const std::string& value,
                      const std::string& comment) {
  const std::regex tag(tag_pattern);
  std::smatch found;
  if (!std::regex_search(text, found, tag)) return false;
  const std::size_t tag_begin = static_cast<std::size_t>(found.position(0));
  const std::size_t tag_end = text.find('>', tag_begin);
  if (tag_end == std::string::npos) return false;
  std::string tag_text = text.substr(tag_begin, tag_end - tag_begin + 1);
  const std::regex attr("\\s" + attribute + "=\"([^\"]*)\"");
  std::smatch value_at;
  if (!std::regex_search(tag_text, value_at, attr)) return false;
  // By position, not regex_replace: a value's leading digits would read as a group number.
  tag_text.replace(static_cast<std::size_t>(value_at.position(1)),
                   static_cast<std::size_t>(value_at.length(1)), value);
  text.replace(tag_begin, tag_end - tag_begin + 1, tag_text + "<!-- " + comment + " -->");
  return true;
}

std::string Escaped(const std::string& name) {
  return std::regex_replace(name, std::regex(R"([.^$|()\[\]{}*+?\\/])"), R"(\$&)");
}

}  // namespace

std::string WriteFittedModel(const std::string& path, const std::vector<FittedParameter>& fitted,
                             const std::string& record_source) {
  std::string text = ReadText(path);
  for (const FittedParameter& p : fitted) {
    const std::string comment = "fitted by nhms-identify to " + record_source + ": " +
                                Number(p.value) + " +- " + Number(1.96 * p.std_error) +
                                " (95 %), start " + Number(p.start);
    bool done = false;
    if (p.name == "mass") {
      // The load's body: the inertial after the cylinder's joint (models/nhms.xml, nhms-model).
      done =
          ReplaceAttribute(text, R"(<inertial\b[^>]*\smass=")", "mass", Number(p.value), comment);
    } else if (p.name == "stiffness" || p.name == "damping") {
      done =
          ReplaceAttribute(text, R"(<joint\b[^>]*type="slide")", p.name, Number(p.value), comment);
    } else {
      done = ReplaceAttribute(text, "<numeric\\s+name=\"" + Escaped(p.name) + "\"", "data",
                              Number(p.value), comment);
    }
    if (!done) {
      throw InputError(path + ": cannot find where " + p.name +
                       " is written to put the fitted "
                       "value there");
    }
  }
  return text;
}

}  // namespace nhms
