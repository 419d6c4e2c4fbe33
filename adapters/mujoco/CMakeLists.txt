crossdyn_adapter_summary("mujoco: not yet written")
