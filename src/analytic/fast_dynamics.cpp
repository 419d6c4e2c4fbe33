// The scalar types FastDynamicsT is built for.
#include "analytic/fast_dynamics.hpp"

#include "analytic/fast_dynamics_impl.hpp"

namespace crossdyn::analytic {

template class FastDynamicsT<double>;

}  // namespace crossdyn::analytic
