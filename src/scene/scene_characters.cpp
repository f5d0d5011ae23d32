#include "scene/scene_characters.h"

#include "core/error.h"

namespace shutter {

void check_scene_characters(std::string_view text, const std::string& source_name) {
  // Just enough of TOML's lexical structure to tell comments from strings: a '#' inside a
  // string starts no comment. Where this differs from TOML (a closing delimiter followed by
  // extra quotes) it sees a string where there is none, which only refuses more.
  enum class In { code, comment, basic, literal, multiline_basic, multiline_literal };
  In in = In::code;
  int line = 1, column = 1;
  auto advance = [&](std::size_t& i, std::size_t n) {
    for (std::size_t k = 0; k < n && i < text.size(); ++k, ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
  };
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80 && in != In::comment) {
      throw InputError(source_name + ":" + std::to_string(line) + ":" + std::to_string(column) +
                       ": a non-ASCII character outside a comment (scene files are ASCII)");
    }
    const std::string_view rest = text.substr(i);
    std::size_t step = 1;
    switch (in) {
      case In::code:
        if (c == '#') {
          in = In::comment;
        } else if (rest.starts_with("\"\"\"")) {
          in = In::multiline_basic, step = 3;
        } else if (rest.starts_with("'''")) {
          in = In::multiline_literal, step = 3;
        } else if (c == '"') {
          in = In::basic;
        } else if (c == '\'') {
          in = In::literal;
        }
        break;
      case In::comment:
        if (c == '\n') in = In::code;
        break;
      case In::basic:
        if (c == '\\' && rest.size() > 1 && rest[1] != '\n') {
          step = 2;
        } else if (c == '"' || c == '\n') {
          in = In::code;
        }
        break;
      case In::literal:
        if (c == '\'' || c == '\n') in = In::code;
        break;
      case In::multiline_basic:
        if (c == '\\' && rest.size() > 1 && rest[1] != '\n') {
          step = 2;
        } else if (rest.starts_with("\"\"\"")) {
          in = In::code, step = 3;
        }
        break;
      case In::multiline_literal:
        if (rest.starts_with("'''")) in = In::code, step = 3;
        break;
    }
    advance(i, step);
  }
}

}  // namespace shutter
