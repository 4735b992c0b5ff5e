// Random kinematic trees and states for kernel tests.
#pragma once

#include <random>

#include "solver/model.hpp"

namespace heavesim::testmodels {

struct RandomTreeOptions {
  int nbodies = 10;
  bool all_joint_types = true;     ///< revolute, prismatic, spherical, free, fixed
  bool depth_first = false;        ///< false: parents drawn at random (valid, not depth-first)
};

Model randomTree(std::mt19937& rng, const RandomTreeOptions& opt);
/// Serial chain of n revolute joints about random (not axis-aligned) axes.
Model randomRevoluteChain(std::mt19937& rng, int n);
Eigen::VectorXd randomConfiguration(std::mt19937& rng, const Model& model);
Eigen::VectorXd randomVector(std::mt19937& rng, int n, double scale = 1.0);
Mat6 randomInertia(std::mt19937& rng);
SE3 randomTransform(std::mt19937& rng, double scale = 1.0);

}  // namespace heavesim::testmodels
