// parse_script(): the public entry point. Errors travel inside the parser as
// exceptions and leave it as one Result, three lines long (script_error.h).
#include <exception>
#include <new>

#include "script_lexer.h"
#include "script_parser.h"

namespace shardkit::sim {

Result<Script> parse_script(std::string_view text, const std::string& file_name) {
  std::vector<std::string_view> lines;
  try {
    lines = detail::split_lines(text);
    return detail::ScriptParser(lines, file_name).parse();
  } catch (const detail::ScriptError& e) {
    const SourceLocation at{file_name, static_cast<int>(e.line + 1), 0};
    return input_error(detail::format_error(at, lines[e.line], e.offset, e.message));
  } catch (const std::bad_alloc&) {
    return internal_error(located({file_name}, "out of memory while reading the script"));
  } catch (const std::exception& e) {
    return internal_error(located({file_name}, std::string("internal error while reading the script: ") + e.what()));
  }
}

}  // namespace shardkit::sim
