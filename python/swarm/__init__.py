"""The swarm's runs from Python.

swarm.log_frames  a run's LCM log as pandas data frames, one per channel
swarm.types       the generated message types (swarmmsg, lcm-gen -p) by fingerprint
swarm.mcap_export a run's log as MCAP with Foxglove schemas (swarm-export; its tick_messages
                  also feed swarm-view --foxglove, swarm/view/foxglove_live.py)

The message types are generated at build time into build/python/swarmmsg;
build/bin/swarm-python is an interpreter that can import both.
"""
