// The scalar types LagrangianT is built for.
#include "analytic/lagrangian.hpp"

#include "analytic/lagrangian_impl.hpp"

namespace crossdyn::analytic {

template class LagrangianT<double>;

}  // namespace crossdyn::analytic
