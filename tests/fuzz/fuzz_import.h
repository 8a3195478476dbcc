#pragma once
// Import options for the importer targets: the same part analysis on a tenth of its surface
// samples and shape-distribution pairs, so one input takes milliseconds in the instrumented build rather than a large part
// of the 1 s an input may take (the analysis's cost is its sample counts, whatever the file).
#include "database/import_labeled_off.h"

namespace s2d::fuzz {

inline database::ImportOptions fuzz_import_options() {
    database::ImportOptions o;
    o.analysis.model_samples = 600;
    o.analysis.part_samples = 150;
    o.analysis.d2_pairs = 2000;
    return o;
}

}  // namespace s2d::fuzz
