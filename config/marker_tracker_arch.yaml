# marker_tracker for the foam arch: its markers are 15 mm (2 cm apart on its top).
expected_ids: [1, 2, 3]       # required: the ids of config/fem_server.yaml's features (sim: sim_world's)
tag_size: 0.015               # m (config/sim_world_arch.yaml)
quad_decimate: 1.5
threads: 1
