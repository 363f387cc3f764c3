# marker_tracker: the AprilTag 36h11 markers at the object's feature points.
expected_ids: [1, 2, 3]       # required: the ids of config/fem_server.yaml's features (sim: sim_world's)
tag_size: 0.02                # m, black border to black border (sim_world's marker_size)
quad_decimate: 1.5
threads: 1
