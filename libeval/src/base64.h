#pragma once

// Base64 (RFC 4648, with padding), for PNGs embedded in report.html as data URIs.

#include <string>

namespace rose::eval {

std::string base64_encode(const std::string& bytes);

}  // namespace rose::eval
