#pragma once
// Node distributions in [0, 1] for the lifting-surface mesh. Cosine spacing clusters nodes where
// the loading varies fastest: the leading and trailing edges chordwise, root and tip spanwise
// (Katz & Plotkin, sec. 12.3, recommend it for vortex-lattice convergence).
#include <vector>

#include "common/case_model.hpp"

namespace rw::panel {

// n + 1 nodes from 0 to 1 inclusive, n >= 1:
//  uniform:       s_k = k / n
//  cosine, root_and_tip: s_k = (1 - cos(pi k / n)) / 2   (clustered at both ends)
//  tip:           s_k = sin(pi k / (2 n))                (clustered at s = 1 only)
//  root:          (not an option of the case; root-only clustering is the mirror of tip)
std::vector<double> node_distribution(Spacing spacing, int n);

}  // namespace rw::panel
