#pragma once
// Every CSV file sptune writes is RFC 4180, so any CSV reader sees as many
// fields in the header as in each row: a field holding a comma, a double
// quote, CR or LF is enclosed in double quotes with its quotes doubled (e.g.
// the objective label `worst rms_error[x,y,z]`). Lines end in LF, not the
// RFC's CRLF: every common reader accepts both, and gnuplot/awk want LF.
//
// It lives in lib/config, the bottom layer that lib/, optim/ and cli/ may all
// include. ga/ may not include lib/; it writes no CSV, and a ga/ writer would
// need its own copy rather than a layering exception.
#include <string>
#include <string_view>
#include <vector>

namespace sptune {

// `text` as one CSV field: unchanged unless it needs quoting.
std::string csv_field(std::string_view text);

// The fields joined by commas, each through csv_field, ending in '\n'.
std::string csv_line(const std::vector<std::string>& fields);

}  // namespace sptune
