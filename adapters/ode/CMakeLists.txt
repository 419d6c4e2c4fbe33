crossdyn_adapter_summary("ode: not yet written")
