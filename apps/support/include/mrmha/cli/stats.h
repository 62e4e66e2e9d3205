#pragma once
// Summaries and number formatting shared by the commands and the experiment
// programs. Pure functions, thread-safe.

#include <string>
#include <vector>

namespace mrmha::cli {

/// The median of a sample; NaN when it is empty (nothing to summarise).
[[nodiscard]] double median(std::vector<double> v);
/// The mean of a sample; NaN when it is empty.
[[nodiscard]] double mean(const std::vector<double>& v);
/// `v` with `digits` decimals, "n/a" when it is NaN (no runs to summarise).
[[nodiscard]] std::string fixed(double v, int digits);
/// `d` as printf's %g writes it ("10", "1.5").
[[nodiscard]] std::string number_text(double d);

}  // namespace mrmha::cli
