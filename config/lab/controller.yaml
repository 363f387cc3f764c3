# controller on the lab robot: eq. 26 at 60 Hz, as config/controller.yaml, in the lab's workspace.
rate: 60                     # Hz
law: dynamic                 # dynamic (eq. 26) | quasi_static (eq. 11, no gamma) | broyden (model-free)
lambda: 1.5                  # 1/s, the paper's gain
max_linear_speed: 0.10       # m/s, twist saturation (direction kept)
max_angular_speed: 0.50      # rad/s
max_feature_age: 0.15        # s: older FEATURE_POINTS -> explicit stop
max_model_age: 0.15          # s: older DEFORMATION_MODEL -> explicit stop
require_tracked: true        # stop when fem_server flags the model untracked (no cloud for untracked_after): the model alone is open loop
refuse_infeasible: true      # refuse a task the feasibility check rejects
command_timeout: 0.1         # s, validity of each GRIPPER_CMD at the bridge (capped by the bridge's)
# key_file: /etc/femservo/command.key   # sign every GRIPPER_CMD and take only signed TASKs (docs/SECURITY.md); the
                             # bridge's key must match. Default: --key-file, $FEMSERVO_KEY_FILE, else the host key.
# task_max_age: 5            # s a signed TASK's stamp may differ from this host's clock
feasibility: {max_translation: 0.30, max_rotation: 1.2, warn_residual: 0.005, refuse_residual: 0.03}
# The gripper's box, the bridge's (config/lab/robot_bridge.yaml workspace): the twist never pushes through
# it, and a target beyond it ends the task as "unreachable: workspace".
workspace: {min: [0.25, -0.45, 0.10], max: [0.75, 0.45, 0.70]}
