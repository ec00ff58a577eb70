"""The simulated device: Hamiltonian, pulses, propagators, superoperators, noise, open-system engine.

May import ``wahwah.config`` (and ``io``, ``cache``); knows nothing of gate tables, experiments or files.
"""
