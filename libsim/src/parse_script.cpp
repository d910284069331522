// parse_script(): the public entry point. Errors travel inside the parser as
// exceptions and leave it as one Result, three lines long (script_error.h).
#include "script_lexer.h"
#include "shardkit/guard.h"
#include "script_parser.h"

namespace shardkit::sim {

Result<Script> parse_script(std::string_view text, const std::string& file_name) {
  return guard(file_name, "reading the script", [&]() -> Result<Script> {
    std::vector<std::string_view> lines = detail::split_lines(text);
    try {
      return detail::ScriptParser(lines, file_name).parse();
    } catch (const detail::ScriptError& e) {
      const SourceLocation at{file_name, static_cast<int>(e.line + 1), 0};
      return input_error(detail::format_error(at, lines[e.line], e.offset, e.message));
    }
  });
}

}  // namespace shardkit::sim
