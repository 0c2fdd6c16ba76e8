// The five interpreted formulations, compiled once for double. Their headers declare these
// instantiations extern, so that the tests and tools that call them (every test file, dyngen
// eval, dyngen-bench) do not each compile them again: that was about a third of the compile
// time of a test file. Other scalars (binary128, GiNaC::ex, the operation counter, dual
// numbers) are instantiated where they are used.
#include "dyngen/formulations.hpp"

namespace dyngen {

template JointVector<double> lagrange_euler<double>(const Model<double>&, const JointVector<double>&,
                                                    const JointVector<double>&, const JointVector<double>&);
template JointVector<double> recursive_lagrange<double>(const Model<double>&, const JointVector<double>&,
                                                        const JointVector<double>&, const JointVector<double>&);
template JointVector<double> recursive_lagrange_3x3<double>(const Model<double>&, const JointVector<double>&,
                                                            const JointVector<double>&, const JointVector<double>&);
template JointVector<double> newton_euler<double>(const Model<double>&, const JointVector<double>&,
                                                  const JointVector<double>&, const JointVector<double>&);
template JointVector<double> improved_newton_euler<double>(const Model<double>&, const JointVector<double>&,
                                                           const JointVector<double>&, const JointVector<double>&);

}  // namespace dyngen
