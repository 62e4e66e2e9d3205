# mrmha::macro: macro-actions from bilinear spatiotemporal bases (thesis chapter 3, docs/macro_actions.md):
# the step data set from tracked trajectories, the bilinear model, and generation by SLSQP (NLopt).
# NLopt (Debian's libnlopt-cxx-dev, third_party_notes/nlopt.md) is PRIVATE: no public header names it.
# Found in the top-level CMakeLists (its target must be visible to the install rules).
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "mrmha::macro needs NLopt's C++ build (NLopt::nlopt_cxx): install libnlopt-cxx-dev "
                      "(scripts/setup.sh); found ${NLopt_DIR}")
endif()
mrmha_add_library(NAME macro
  SOURCES src/leg_kinematics.cpp src/dataset.cpp src/model.cpp src/generate.cpp src/pursuit.cpp src/snap.cpp
  PUBLIC_DEPS mrmha::robot mrmha::fullbody
  PRIVATE_DEPS NLopt::nlopt_cxx)
