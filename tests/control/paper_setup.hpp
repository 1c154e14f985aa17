// The paper's simulation set-up for controller tests: its gains (alpha = [11, 1.7, 6],
// beta = [40, 30, 30], K_c = diag(1, 2, 0.1), R_c = diag(0.4, 0.11, 0.5)) and the PERA's motor
// limits ([18.77, 3.32, 7.72] N m), written once for every suite that needs them.
#pragma once

#include "pera/control/passivity_controller.hpp"

namespace pera::control::testing {

inline Vector vec3(double a, double b, double c) {
  Vector v(3);
  v << a, b, c;
  return v;
}

inline PassivityGains paper_gains() {
  PassivityGains g;
  g.alpha = vec3(11, 1.7, 6);
  g.beta = vec3(40, 30, 30);
  g.k_c = vec3(1, 2, 0.1);
  g.r_c = vec3(0.4, 0.11, 0.5);
  return g;
}

inline Vector pera_limits() { return vec3(18.77, 3.32, 7.72); }

}  // namespace pera::control::testing
