#include "scene/scene_text_guard.h"

#include <cctype>

#include "core/error.h"

namespace shutter {

namespace {

// Just enough of TOML's lexical structure to tell comments from strings (a '#' inside a string
// starts no comment) and to follow dotted keys. Where this differs from TOML (a closing
// delimiter followed by extra quotes) it sees a string where there is none, which only refuses
// more.
class SceneTextGuard {
 public:
  SceneTextGuard(std::string_view text, const std::string& source_name)
      : text_(text), source_(source_name) {}

  void run() {
    for (std::size_t i = 0; i < text_.size();) {
      const auto c = static_cast<unsigned char>(text_[i]);
      if (c >= 0x80 && in_ != In::comment) {
        fail("a non-ASCII character outside a comment (scene files are ASCII)");
      }
      advance(i, step(c, text_.substr(i)));
    }
  }

 private:
  enum class In { code, comment, basic, literal, multiline_basic, multiline_literal };

  // How many bytes the token at `rest` takes, changing state as it goes.
  std::size_t step(unsigned char c, std::string_view rest) {
    switch (in_) {
      case In::code:
        return step_code(c, rest);
      case In::comment:
        if (c == '\n') in_ = In::code;
        return 1;
      case In::basic:
        if (c == '\\' && rest.size() > 1 && rest[1] != '\n') return 2;
        if (c == '"' || c == '\n') in_ = In::code;
        return 1;
      case In::literal:
        if (c == '\'' || c == '\n') in_ = In::code;
        return 1;
      case In::multiline_basic:
        if (c == '\\' && rest.size() > 1 && rest[1] != '\n') return 2;
        if (rest.starts_with("\"\"\"")) return in_ = In::code, 3;
        return 1;
      case In::multiline_literal:
        if (rest.starts_with("'''")) return in_ = In::code, 3;
        return 1;
    }
    return 1;
  }

  // Outside strings and comments. A dotted key is a chain of bare or quoted parts joined by
  // dots with optional blanks; any other character ends the chain.
  std::size_t step_code(unsigned char c, std::string_view rest) {
    if (c == '.') {
      if (++key_dots_ >= max_key_depth) {
        fail("a dotted key of more than " + std::to_string(max_key_depth) +
             " parts (scene keys have at most three)");
      }
      return 1;
    }
    if (c == '#') return in_ = In::comment, key_dots_ = 0, 1;
    if (rest.starts_with("\"\"\"")) return in_ = In::multiline_basic, 3;
    if (rest.starts_with("'''")) return in_ = In::multiline_literal, 3;
    if (c == '"') return in_ = In::basic, 1;
    if (c == '\'') return in_ = In::literal, 1;
    if (!(std::isalnum(c) || c == '_' || c == '-' || c == ' ' || c == '\t')) key_dots_ = 0;
    return 1;
  }

  void advance(std::size_t& i, std::size_t n) {
    for (std::size_t k = 0; k < n && i < text_.size(); ++k, ++i) {
      if (text_[i] == '\n') {
        ++line_;
        column_ = 1;
      } else {
        ++column_;
      }
    }
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(source_ + ":" + std::to_string(line_) + ":" + std::to_string(column_) + ": " +
                     message);
  }

  std::string_view text_;
  const std::string& source_;
  In in_ = In::code;
  int line_ = 1, column_ = 1;
  int key_dots_ = 0;  // dots in the dotted key being read
};

}  // namespace

void check_scene_text(std::string_view text, const std::string& source_name) {
  SceneTextGuard(text, source_name).run();
}

}  // namespace shutter
