#pragma once
// Variants of models/nhms.xml for tests of what the model may and may not say.

#include <string>

namespace nhms::test {

// The text of models/nhms.xml.
std::string DefaultModelText();

// `text` with the first `from` replaced by `to`; fails the test if `from` is absent.
std::string Replace(const std::string& text, const std::string& from, const std::string& to);
// `text` with every `from` replaced by `to` (at least one).
std::string ReplaceAll(const std::string& text, const std::string& from, const std::string& to);
// models/nhms.xml with its one cylinder twice: cylinders "a" and "b" (parts "a/lugre_bristle", ...,
// numerics "a/area", ...) on two independent loads, bodies "a/load" and "b/load" on joints
// "a/piston" and "b/piston", each as the one load of models/nhms.xml.
std::string TwoCylinderModelText();

// `text` with custom numeric `name` set to `data`.
std::string WithNumeric(const std::string& text, const std::string& name, const std::string& data);

}  // namespace nhms::test
