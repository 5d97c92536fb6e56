// A copy of a generated module's descriptor with some of its constants
// changed or removed: how a test shows the runtime a module that breaks the
// contract of templates/rumex_nlp.h, without generating one.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "rumex_nlp.h"

namespace rumex::test {

class EditedModule {
 public:
  explicit EditedModule(const rumex_nlp& original)
      : nlp_(original), constants_(original.constants, original.constants + original.n_constants) {
    repoint();
  }
  EditedModule(const EditedModule&) = delete;
  EditedModule& operator=(const EditedModule&) = delete;

  // Changes the constant, or adds it.
  EditedModule& set(const std::string& name, double value) {
    for (rumex_nlp_constant& c : constants_)
      if (name == c.name) {
        c.value = value;
        return *this;
      }
    constants_.push_back({names_.emplace_back(name).c_str(), value});
    repoint();
    return *this;
  }
  // Removes every constant whose name starts with `prefix`.
  EditedModule& remove(const std::string& prefix) {
    std::erase_if(constants_, [&](const rumex_nlp_constant& c) { return std::string(c.name).starts_with(prefix); });
    repoint();
    return *this;
  }
  const rumex_nlp& nlp() const { return nlp_; }

 private:
  void repoint() {
    nlp_.constants = constants_.data();
    nlp_.n_constants = static_cast<int>(constants_.size());
  }
  rumex_nlp nlp_;
  std::vector<rumex_nlp_constant> constants_;
  std::deque<std::string> names_;  // stable storage for added names
};

}  // namespace rumex::test
