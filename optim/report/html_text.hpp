#pragma once
// Text into the report's HTML and SVG: markup characters escaped, numbers in
// a few significant digits the same on every machine.
#include <string>
#include <string_view>

namespace sptune::report {

// &, <, >, " and ' as entities: safe in element text and in quoted attributes.
std::string escape(std::string_view text);

// `v` in `digits` significant digits ("-0" as "0"); non-finite as "nan"/"inf".
std::string number(double v, int digits = 4);

// A file's bytes as a data: URL of `mime` type, percent-encoding only what a
// URL inside a quoted HTML attribute cannot hold (a figure embedded as an
// image stays about its own size, where base64 would add a third).
std::string data_url(std::string_view bytes, std::string_view mime);

}  // namespace sptune::report
