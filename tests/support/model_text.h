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
// `text` with custom numeric `name` set to `data`.
std::string WithNumeric(const std::string& text, const std::string& name, const std::string& data);

}  // namespace nhms::test
