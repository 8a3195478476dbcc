#pragma once
// Import options for the importer targets: the same part analysis on 200 surface samples of
// the model (6,000 in a build), 50 per part (1,500) and 500 pairs for each part's shape
// distribution (20,000), so one input takes milliseconds in the instrumented build rather than
// a large part of the 1 s an input may take (the analysis's cost is its sample counts, whatever
// the file). With a tenth of the samples (600, 150, 2,000), fuzz_obj's grown corpus took 53 ms
// an input; with these, 19 ms.
#include "database/import_labeled_off.h"

namespace s2d::fuzz {

inline database::ImportOptions fuzz_import_options() {
    database::ImportOptions o;
    o.analysis.model_samples = 200;
    o.analysis.part_samples = 50;
    o.analysis.d2_pairs = 500;
    return o;
}

}  // namespace s2d::fuzz
