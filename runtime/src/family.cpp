// The dynamics family, interpreted, compiled once for double (as runtime/src/formulations.cpp
// does for the five formulations): their headers declare these instantiations extern.
#include "dyngen/bias_forces.hpp"
#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/coriolis_matrix.hpp"
#include "dyngen/forward_dynamics.hpp"
#include "dyngen/forward_dynamics_derivatives.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"
#include "dyngen/inverse_inertia_matrix.hpp"

namespace dyngen {

template JointMatrix<double> composite_rigid_body_inertia<double>(const Model<double>&,
                                                                  const JointVector<double>&);
template JointVector<double> coriolis_centrifugal_newton_euler<double>(const Model<double>&,
                                                                       const JointVector<double>&,
                                                                       const JointVector<double>&);
template JointVector<double> gravity_newton_euler<double>(const Model<double>&, const JointVector<double>&);
template ForwardDynamics<double> forward_dynamics_composite<double>(const Model<double>&,
                                                                    const JointVector<double>&,
                                                                    const JointVector<double>&,
                                                                    const JointVector<double>&);
template JointVector<double> forward_dynamics<double>(const Model<double>&, const JointVector<double>&,
                                                      const JointVector<double>&, const JointVector<double>&);
template double mechanical_energy<double>(const Model<double>&, const JointVector<double>&,
                                          const JointVector<double>&);
template JointMatrix<double> inverse_inertia_matrix<double>(const Model<double>&, const JointVector<double>&);
template JointMatrix<double> coriolis_matrix<double>(const Model<double>&, const JointVector<double>&,
                                                     const JointVector<double>&);
template InverseDynamicsDerivatives<double> inverse_dynamics_derivatives<double>(const Model<double>&,
                                                                                 const JointVector<double>&,
                                                                                 const JointVector<double>&,
                                                                                 const JointVector<double>&);
template JointMatrix<double> coriolis_matrix_newton_euler<double>(const Model<double>&,
                                                                  const JointVector<double>&,
                                                                  const JointVector<double>&);
template ForwardDynamicsDerivatives<double> forward_dynamics_derivatives<double>(const Model<double>&,
                                                                                 const JointVector<double>&,
                                                                                 const JointVector<double>&,
                                                                                 const JointVector<double>&);

}  // namespace dyngen
