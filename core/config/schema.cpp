// schema.cpp — key declarations and the set of known keys.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "config/edit_distance.h"
#include "config/text.h"
#include "swarmsim/config.h"
#include "swarmsim/output.h"

namespace swarmsim {

const char* valueTypeName(ValueType t) {
  switch (t) {
    case ValueType::Int:
      return "int";
    case ValueType::Real:
      return "real";
    case ValueType::Bool:
      return "bool";
    case ValueType::String:
      return "string";
    case ValueType::Choice:
      return "choice";
    case ValueType::Path:
      return "path";
  }
  return "unknown";
}

// the declaration helpers turn typed defaults into the text a file would hold
KeyDecl intKey(std::string name, std::optional<int64_t> def, double min, double max,
               std::string doc) {
  KeyDecl decl{std::move(name), ValueType::Int, std::nullopt, min, max, {}, std::move(doc), {}};
  if (def) decl.defaultText = std::to_string(*def);
  return decl;
}

KeyDecl realKey(std::string name, std::optional<double> def, double min, double max,
                std::string doc) {
  KeyDecl decl{std::move(name), ValueType::Real, std::nullopt, min, max, {}, std::move(doc), {}};
  if (def) decl.defaultText = formatNumber(*def);
  return decl;
}

KeyDecl boolKey(std::string name, std::optional<bool> def, std::string doc) {
  KeyDecl decl;
  decl.name = std::move(name);
  decl.type = ValueType::Bool;
  if (def) decl.defaultText = *def ? "true" : "false";
  decl.doc = std::move(doc);
  return decl;
}

KeyDecl stringKey(std::string name, std::optional<std::string> def, std::string doc,
                  ValueCheck check) {
  KeyDecl decl;
  decl.name = std::move(name);
  decl.type = ValueType::String;
  decl.defaultText = std::move(def);
  decl.doc = std::move(doc);
  decl.check = std::move(check);
  return decl;
}

KeyDecl choiceKey(std::string name, std::optional<std::string> def,
                  std::vector<std::string> choices, std::string doc) {
  KeyDecl decl;
  decl.name = std::move(name);
  decl.type = ValueType::Choice;
  decl.defaultText = std::move(def);
  decl.choices = std::move(choices);
  decl.doc = std::move(doc);
  return decl;
}

KeyDecl pathKey(std::string name, std::optional<std::string> def, std::string doc) {
  KeyDecl decl;
  decl.name = std::move(name);
  decl.type = ValueType::Path;
  decl.defaultText = std::move(def);
  decl.doc = std::move(doc);
  return decl;
}

namespace {
// a declaration that cannot work is a programming error in the module that declares it
void requireSound(const KeyDecl& decl) {
  const std::string what = "schema: key '" + decl.name + "': ";
  if (!config_text::isKeyName(decl.name)) {
    throw std::logic_error(what + "not a valid key name ([A-Za-z_][A-Za-z0-9_.]*)");
  }
  if (decl.doc.find_first_of("\r\n") != std::string::npos) {
    throw std::logic_error(what + "the doc must be one line");
  }
  if (decl.min > decl.max) throw std::logic_error(what + "min is above max");
  if (decl.type == ValueType::Choice) {
    if (decl.choices.empty()) throw std::logic_error(what + "a choice key needs choices");
    for (const std::string& choice : decl.choices) {
      if (choice.empty() || !config_text::isWritableValue(choice)) {
        throw std::logic_error(what + "choice '" + choice + "' cannot be written in a file");
      }
    }
  }
  // the default must pass the same checks as a value from a file
  if (decl.defaultText) {
    if (!config_text::isWritableValue(*decl.defaultText)) {
      throw std::logic_error(what + "default '" + *decl.defaultText +
                             "' cannot be written in a file");
    }
    const std::string problem = checkValue(decl, *decl.defaultText);
    if (!problem.empty()) throw std::logic_error(what + "bad default: " + problem);
  }
}
}  // namespace

void Schema::add(KeyDecl decl) {
  if (index_.count(decl.name) != 0) {
    throw std::logic_error("schema: key '" + decl.name + "' declared twice");
  }
  requireSound(decl);
  index_.emplace(decl.name, keys_.size());
  keys_.push_back(std::move(decl));
}

void Schema::add(const std::vector<KeyDecl>& decls) {
  for (const KeyDecl& decl : decls) add(decl);
}

const KeyDecl* Schema::find(std::string_view name) const {
  const auto found = index_.find(name);
  return found == index_.end() ? nullptr : &keys_[found->second];
}

std::string Schema::closest(std::string_view name) const {
  // close enough: at most max(2, a third of the name's length) edits; ties go to the first key.
  // No key is near a name of over kMaxSuggestedLength characters: none is looked for
  if (name.size() > kMaxSuggestedLength) return "";
  const size_t allowed = std::max<size_t>(2, name.size() / 3);
  const KeyDecl* best = nullptr;
  size_t bestDistance = allowed + 1;
  for (const KeyDecl& decl : keys_) {
    // (the lengths alone differ by more edits than allowed)
    const size_t gap = decl.name.size() > name.size() ? decl.name.size() - name.size()
                                                      : name.size() - decl.name.size();
    if (gap > allowed) continue;
    const size_t distance = editDistance(name, decl.name);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = &decl;
    }
  }
  return best ? best->name : "";
}

}  // namespace swarmsim
