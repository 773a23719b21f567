#pragma once
// Strict parsing of text fields: the whole field must be a number.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triact {

std::optional<double> parseDouble(std::string_view text);
std::optional<long long> parseInt(std::string_view text);
std::string trim(std::string_view text);
std::vector<std::string> splitCsvLine(std::string_view line);
// True for lowercase identifiers: [a-z][a-z0-9_]*
bool isLowercaseIdentifier(std::string_view text);
// "000042" from 42; frame numbers in file names are 6 digits.
std::string frameFileStem(int frame);

}  // namespace triact
