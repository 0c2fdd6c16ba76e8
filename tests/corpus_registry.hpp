// The generated torque functions of the real URDF arms of ../shared/urdf/corpus, compiled in the
// build tree with the firmware flags (tests/urdf_corpus.cmake).
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

struct CorpusArm {
  std::string name;     // the arm's entry in tests/urdf_corpus.cmake
  std::string file;     // absolute path of the URDF file
  std::string base, tip;
  std::vector<std::pair<std::string, double>> locks;
  bool lock_rest = false;
  double lock_rest_value = 0;
  bool friction = true;  // the joints' friction of the file in the torques (dyngen generate's default, --friction all)
                          // and the O(n) formulations only
  int dof = 0;
  std::array<void (*)(const double*, const double*, const double*, double*), 5> tau;  // dyngen::kFormulations' order
  std::vector<const char*> joint_names;  // <NAME>_JOINT_NAMES of the header
  std::string base_link, tip_link;       // <NAME>_BASE_LINK, _TIP_LINK
};

const std::vector<CorpusArm>& corpus_arms();
