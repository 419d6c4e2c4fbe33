// The scalar types LagrangianT is built for.
#include "analytic/lagrangian.hpp"

#include "analytic/lagrangian_impl.hpp"
#include "analytic/quad.hpp"

namespace crossdyn::analytic {

template class LagrangianT<double>;
template class LagrangianT<long double>;
template class LagrangianT<Quad>;  // the reference and the precision ladder

}  // namespace crossdyn::analytic
