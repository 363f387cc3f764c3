# camera_capture on a RealSense D435 (deploy/lab-*.yaml). The device gives
# its own intrinsics, lens and depth scale; depth is aligned to colour (rs2::align).
# Built with librealsense2 only (femservo_camera_capture --version says).
backend: realsense
rate: 30                     # Hz: the D435 streams at 30 fps at 640 x 480
color_encoding: raw          # on one host raw is cheapest; jpeg when images cross the network
depth_encoding: raw
