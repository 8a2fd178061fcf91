#pragma once
/// @file report/sweep_csv.hpp
/// A sweep's cases as CSV (`airplane sweep --csv`): a header line naming each column with its
/// unit (the first is the swept key), then one line per case. The header and the rows are
/// separate so that the pieces of a sharded sweep concatenate into the whole.

#include <string>

#include "airplane/study.hpp"

namespace airplane {

/// The header line; `neutral` adds each case's neutral_dihedral_deg.
std::string sweep_csv_header(const std::string& value_key, bool neutral);
/// One case's line (numbers with 10 significant digits).
std::string sweep_csv_row(const CaseResult& c, bool neutral);

}  // namespace airplane
