// Where report.html's 3D replays get their robot and terrain (reports/html_report.h ReplaySources): from the suite
// results.json records (context.suite, as resolved), the robots room's loader and the runner's own terrain function
// (MakeEpisodeTerrain), so that a replay shows the ground the episode walked on, for `run`, `report DIR` and `merge`
// alike. reports/ cannot do this itself: robot names and terrain generators are bench's to resolve.
#pragma once

#include <string>

#include "reports/height_grid.h"
#include "reports/html_report.h"
#include "reports/results_model.h"
#include "terrains/heightfield.h"

namespace locobench::bench {

// A terrain as the reports draw it: cells centred on the heightfield's samples.
reports::HeightGrid ToHeightGrid(const terrains::Heightfield& heightfield);

// Sources for the episodes of `results`, read from the directory `dir`. When the recorded suite cannot be read back
// (a results.json of an older build, say), the sources are empty and say why.
reports::ReplaySources SuiteReplaySources(const reports::Results& results, const std::string& dir);

}  // namespace locobench::bench
