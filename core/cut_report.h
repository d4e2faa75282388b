// The report of a cut, shared by the CLI (`hexcut cut --json`), the JS API and the page.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/cut.h"
#include "core/quality_fields.h"
#include "core/vtk_io.h"

namespace hexcut {

const char* keep_name(Keep keep);
Result<Keep> parse_keep(const std::string& text);

// Options, counts, time per stage, warnings, quality statistics and check findings.
nlohmann::json to_json(const CutResult& result, const CutOptions& options);
// The same for people: counts, the paper-style quality table, the check verdict.
std::string format_cut_report(const CutResult& result, const CutOptions& options);

// Cell arrays written with a cut mesh (besides its region): 'invalid' (1 for inverted or
// degenerate hexes, so a bad result shows its bad cells), then the quality fields.
std::vector<CellField> cut_cell_fields(MeshQuality&& quality);

}  // namespace hexcut
