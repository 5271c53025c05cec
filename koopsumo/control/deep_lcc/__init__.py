"""DeeP-LCC (Wang et al., IEEE TCST 2023): controller (:mod:`.controller`), the
plant-independent Hankel QP (:mod:`.core`) and its offline data set (:mod:`.data`,
collected in SUMO by :mod:`koopsumo.sim.excitation`)."""

#: this module is the built-in controller of its name (koopsumo.control.registry)
CONTROLLER = "controller:DeepLcc"
