#pragma once
#include "ui/project/ProjectSnapshot.h"

namespace flutter::ui::test {

// Two materials (one assumed), one specimen with one item of every kind and a series of three
// runs (one simulated), one airfoil frame.
ProjectSnapshot sampleSnapshot();

}  // namespace flutter::ui::test
