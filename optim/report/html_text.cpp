#include "optim/report/html_text.hpp"

#include <cmath>
#include <cstdio>

namespace sptune::report {

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string number(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

std::string data_url(std::string_view bytes, std::string_view mime) {
  std::string out = "data:";
  out += mime;
  out += ',';
  out.reserve(out.size() + bytes.size() + bytes.size() / 16);
  static const char hex[] = "0123456789ABCDEF";
  for (unsigned char c : bytes) {
    // A URL parser drops tabs and line breaks (they would join SVG tokens),
    // '%' and '#' mean something in a URL, the rest ends or breaks the attribute.
    if (c < 0x20 || c == 0x7f || c == '%' || c == '#' || c == '"' || c == '&' || c == '<' || c == '>' || c == '\'') {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

}  // namespace sptune::report
