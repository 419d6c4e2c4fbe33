crossdyn_adapter_summary("bullet: not yet written")
