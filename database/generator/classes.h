#pragma once
// One shape program per class: each draws its model's family and part variants, records them
// in `g.style`, and adds the labelled pieces (database/generator/<class>.cpp).
#include "database/generator.h"
#include "database/generator/shapes.h"

namespace s2d::database::shapes {

void chair(GeneratedModel& g, Dice& d, double coherence);
void table(GeneratedModel& g, Dice& d, double coherence);
void airplane(GeneratedModel& g, Dice& d, double coherence);
void bird(GeneratedModel& g, Dice& d, double coherence);
void vase(GeneratedModel& g, Dice& d, double coherence);
void lamp(GeneratedModel& g, Dice& d, double coherence);

}  // namespace s2d::database::shapes
