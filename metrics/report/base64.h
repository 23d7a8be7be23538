// Base64 (RFC 4648, with padding): binary data inside an HTML data URI.
#pragma once

#include <string>

namespace nodlab::metrics::report {

std::string Base64Encode(const std::string& bytes);

}  // namespace nodlab::metrics::report
