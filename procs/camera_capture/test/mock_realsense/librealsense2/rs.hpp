// Stand-in of librealsense2 <librealsense2/rs.hpp>: the C++ API subset
// femservo's realsense backend uses (see ../README.md), nothing else.
#pragma once

#include "librealsense2/h/rs_types.h"
#include "librealsense2/hpp/rs_device.hpp"
#include "librealsense2/hpp/rs_frame.hpp"
#include "librealsense2/hpp/rs_pipeline.hpp"
#include "librealsense2/hpp/rs_processing.hpp"
#include "librealsense2/hpp/rs_sensor.hpp"
#include "librealsense2/hpp/rs_types.hpp"
