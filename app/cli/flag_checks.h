// Validators for numeric flags. CLI11's own Range lets NaN through (every
// comparison with NaN is false), and a huge value that parses is still
// nonsense or a memory bomb: every numeric flag of nadir-cli takes one of
// these, so a bad value is one line naming the flag and the value.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace nadir::cli {

// A finite number in [lo, hi].
CLI::Validator finite_in(double lo, double hi);
// A finite number in (0, hi].
CLI::Validator positive_up_to(double hi);
// An integer in [lo, hi] (CLI11 already refuses what does not fit the type).
CLI::Validator integer_in(long long lo, long long hi);
// A non-negative integer up to `max` (CLI11 reads "-1" into an unsigned
// option as its largest value).
CLI::Validator unsigned_up_to(unsigned long long max);

}  // namespace nadir::cli
