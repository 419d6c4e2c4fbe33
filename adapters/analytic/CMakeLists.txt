crossdyn_add_adapter(analytic SOURCES analytic_engine.cpp LIBRARIES crossdyn_analytic)
crossdyn_adapter_summary("analytic: built (crossdyn's own model)")
