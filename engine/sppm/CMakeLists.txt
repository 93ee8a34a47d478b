# SPPM: camera visible points, the photon hash grid and the progressive renderer.
add_library(lightscope_sppm STATIC camera_rays.cpp visible_points.cpp photon_grid.cpp sppm_renderer.cpp render_job.cpp)
target_link_libraries(lightscope_sppm PUBLIC lightscope_select lightscope_image lightscope_device)
