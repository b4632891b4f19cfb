// `hbird schema`: every scenario key with its type, default, unit and
// description, from the schema itself (so it cannot drift from the reader).
#ifndef HBIRD_CLI_SCHEMA_COMMAND_H_
#define HBIRD_CLI_SCHEMA_COMMAND_H_

#include <iosfwd>

namespace hbird {

class CommandSet;  // command_set.h

// One key per line: path, type, default, unit, then rule and description.
// `markdown`: a Markdown table instead. `width` > 0 (a terminal's columns):
// descriptions are wrapped to it, their lines indented under the first.
void PrintSchema(std::ostream& out, bool markdown, int width = 0);

// The columns of the terminal on standard output, or 0 when it is not one.
int TerminalColumns();

// `hbird schema` (command_set.h).
void AddSchemaCommand(CommandSet& commands);

}  // namespace hbird

#endif  // HBIRD_CLI_SCHEMA_COMMAND_H_
