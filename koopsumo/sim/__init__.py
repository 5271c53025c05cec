"""SUMO side: network/vType generation, head-vehicle profiles, the libsumo session."""
