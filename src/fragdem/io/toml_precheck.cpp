#include "fragdem/io/toml_precheck.hpp"

#include <fmt/format.h>

#include "fragdem/core/error.hpp"
#include "fragdem/io/table_reader.hpp"

namespace fragdem::io {
namespace {

enum class State { kNormal, kComment, kBasic, kLiteral, kMultiBasic, kMultiLiteral };

// The two-byte UTF-8 code point at text[i], when it is one toml++ mishandles.
std::optional<unsigned> hazard_at(std::string_view text, std::size_t i) {
  if (i + 1 >= text.size()) return std::nullopt;
  const auto b0 = static_cast<unsigned char>(text[i]);
  const auto b1 = static_cast<unsigned char>(text[i + 1]);
  if ((b0 & 0xE0) != 0xC0 || (b1 & 0xC0) != 0x80) return std::nullopt;
  const unsigned cp = ((b0 & 0x1Fu) << 6) | (b1 & 0x3Fu);
  if (cp >= 0xA1 && cp <= 0x499) return cp;
  return std::nullopt;
}

std::size_t quote_run(std::string_view text, std::size_t i, char q) {
  std::size_t n = 0;
  while (i + n < text.size() && text[i + n] == q) ++n;
  return n;
}

}  // namespace

std::optional<TomlPrecheckError> precheck_toml(std::string_view text) {
  State state = State::kNormal;
  int line = 1, column = 0;  // column: of the current character once counted
  const auto error = [&](unsigned cp, const char* where) {
    return TomlPrecheckError{
        line, column,
        fmt::format("character U+{:04X} {}; expected ASCII there (put text in quotes, "
                    "e.g. radius = \"5 µm\")",
                    cp, where)};
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      column = 0;
      if (state != State::kMultiBasic && state != State::kMultiLiteral) state = State::kNormal;
      continue;
    }
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++column;  // count code points
    switch (state) {
      case State::kNormal:
        if (c == '#')
          state = State::kComment;
        else if (c == '"' || c == '\'') {
          const bool multi = quote_run(text, i, c) >= 3;
          state = c == '"' ? (multi ? State::kMultiBasic : State::kBasic)
                           : (multi ? State::kMultiLiteral : State::kLiteral);
          if (multi) i += 2, column += 2;
        } else if (const auto cp = hazard_at(text, i)) {
          return error(*cp, "outside a string or comment");
        }
        break;
      case State::kComment:
        break;
      case State::kLiteral:
        if (c == '\'') state = State::kNormal;
        break;
      case State::kMultiLiteral:
      case State::kMultiBasic: {
        const char q = state == State::kMultiBasic ? '"' : '\'';
        if (state == State::kMultiBasic && c == '\\') {
          if (const auto cp = hazard_at(text, i + 1)) return error(*cp, "after a backslash");
          if (i + 1 < text.size() && text[i + 1] != '\n') ++i, ++column;
        } else if (c == q) {
          const std::size_t n = quote_run(text, i, q);
          if (n >= 3) state = State::kNormal;
          i += n - 1;
          column += static_cast<int>(n) - 1;
        }
        break;
      }
      case State::kBasic:
        if (c == '\\') {
          if (const auto cp = hazard_at(text, i + 1)) return error(*cp, "after a backslash");
          ++i, ++column;
        } else if (c == '"') {
          state = State::kNormal;
        }
        break;
    }
  }
  return std::nullopt;
}

toml::table parse_toml_document(std::string_view text, const std::string& file_name,
                                IssueCollector& issues) {
  if (const auto hazard = precheck_toml(text)) {
    issues.add({file_name, hazard->line, hazard->column}, "",
               "TOML syntax error: " + hazard->message);
    throw ScenarioError(issues.take());
  }
  try {
    return toml::parse(text, file_name);
  } catch (const toml::parse_error& e) {
    issues.add(issues.position(e.source()), "",
               fmt::format("TOML syntax error: {}; expected valid TOML (https://toml.io)",
                           e.description()));
    throw ScenarioError(issues.take());
  }
}

}  // namespace fragdem::io
