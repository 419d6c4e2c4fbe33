// The scalar types FastDynamicsT is built for.
#include "analytic/fast_dynamics.hpp"

#include "analytic/fast_dynamics_impl.hpp"
#include "analytic/quad.hpp"

namespace crossdyn::analytic {

template class FastDynamicsT<double>;
template class FastDynamicsT<long double>;
template class FastDynamicsT<Quad>;  // the reference and the precision ladder

}  // namespace crossdyn::analytic
