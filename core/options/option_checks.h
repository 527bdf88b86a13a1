#ifndef VLPG_CORE_OPTIONS_OPTION_CHECKS_H_
#define VLPG_CORE_OPTIONS_OPTION_CHECKS_H_

#include <string>
#include <string_view>

namespace vlpg {

// The field checks of one options struct's validate(). Every failure throws
// std::invalid_argument "<Struct>.<field> must be <rule>, got <value>", so a bad configuration
// names the field to fix and the value that was rejected.
class OptionChecks {
 public:
  // 'owner' names the struct in messages, e.g. "MissionOptions".
  explicit OptionChecks(std::string_view owner) : owner_(owner) {}

  // Throws unless 'ok'; 'rule' says what 'field' must be ("in [0, 1]", ">= 1").
  void require(bool ok, std::string_view field, double value, std::string_view rule) const;
  // 'value' is finite and > 0.
  void positive(double value, std::string_view field) const;
  // 'value' is finite and >= 0.
  void non_negative(double value, std::string_view field) const;
  // 'value' is a probability: in [0, 1].
  void probability(double value, std::string_view field) const;
  // Throws "<Struct>.<field> <message>" for a rule that is no comparison of one number.
  [[noreturn]] void fail(std::string_view field, std::string_view message) const;

 private:
  std::string owner_;
};

// 'options' once options.validate() has passed: lets a constructor validate its options in the
// member initialiser list, before any member is built from them.
template <typename Options>
const Options& validated(const Options& options) {
  options.validate();
  return options;
}

}  // namespace vlpg

#endif  // VLPG_CORE_OPTIONS_OPTION_CHECKS_H_
