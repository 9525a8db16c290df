#pragma once
// A numeric option's range check that also refuses NaN and infinities. CLI11's Range lets
// "nan" through (every comparison with NaN is false), so `--fps nan` reached the engine and
// failed there with exit 1 or 3 instead of being a usage error (exit 2).
#include <CLI/CLI.hpp>
#include <cmath>
#include <sstream>
#include <string>

namespace articula::cli {

template <class T>
CLI::Validator finiteRange(T min, T max) {
    std::ostringstream description;
    description << "[" << min << " - " << max << "]";
    return CLI::Validator(
        [min, max](std::string& input) -> std::string {
            double value = 0;
            if (!CLI::detail::lexical_cast(input, value) || !std::isfinite(value))
                return "Value " + input + " is not a finite number";
            if (value < double(min) || value > double(max)) {
                std::ostringstream out;
                out << "Value " << input << " not in range [" << min << " - " << max << "]";
                return out.str();
            }
            return std::string();
        },
        description.str(), "FINITE RANGE");
}

}  // namespace articula::cli
