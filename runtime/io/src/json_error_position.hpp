// Where in a text nlohmann's parser gives up, for messages: its exceptions
// for numbers beyond a double carry no position, its SAX interface does.
#pragma once

#include <string>

namespace rumex::io::detail {

// The 1-based line at which parsing `text` as JSON fails (1 if it does not).
int json_error_line(const std::string& text);

}  // namespace rumex::io::detail
