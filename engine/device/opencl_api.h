// The OpenCL C++ bindings as the engine uses them: OpenCL 1.2 (what every driver offers, PoCL
// and NVIDIA included), errors as cl::Error exceptions.
#pragma once

#define CL_HPP_ENABLE_EXCEPTIONS
#define CL_HPP_MINIMUM_OPENCL_VERSION 120
#define CL_HPP_TARGET_OPENCL_VERSION 120
#include <CL/opencl.hpp>
