#pragma once
// What a design session holds at one moment: the class and its reference model, the view,
// the part being drawn and its strokes, the retrieval settings, the design, and what the
// system offers now (the candidates for the sketch, the suggestions after a placement).
#include <string>
#include <vector>

#include "engine/database/labels.h"
#include "engine/assembly/design.h"
#include "engine/features/strokes.h"
#include "engine/retrieval/retrieval.h"

namespace s2d::session {

inline constexpr int kCanvasSize = 480;  // strokes are recorded on a canvas this many pixels square

struct SessionState {
    bool has_class = false;
    database::ObjectClass object_class = database::ObjectClass::Chair;
    uint32_t reference_model = 0;  // the class's representative, drawn under the canvas
    float azimuth = 20.0f, elevation = 15.0f;
    std::string label;        // the part being drawn
    features::Sketch sketch;  // its strokes, on the kCanvasSize canvas
    double lambda1 = 0.5, lambda2 = 0.5;
    size_t top = 10;
    assembly::Design design;
    std::vector<retrieval::Candidate> candidates;  // for the sketch, best first
    std::vector<retrieval::PartRef> suggestions;   // adjacent parts to add next
    double last_retrieval_ms = 0.0;
    // With deferred retrieval (the studio): the candidates are still to be computed for this
    // state, which `serial` names (unique within a session).
    bool retrieval_pending = false;
    uint64_t serial = 0;
};

}  // namespace s2d::session
