/// femservo_camera_capture: publishes CAMERA_RGBD (colour + aligned depth) on
/// the image URL, from the simulated camera (renders SIM_OBJECT_TRUTH), a
/// RealSense or a recorded sequence (files). Replaying a recorded log
/// (femservo replay) also stands in for any camera.
#include "procs/camera_capture/camera_process.h"

int main(int argc, char** argv) { return femservo::CameraCaptureMain(argc, argv); }
