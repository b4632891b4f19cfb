# plant: the MJCF stand in MuJoCo (rotors, mixer, perturbations) and the
# controller's model of it (analytic or linearised).
add_library(hbird_plant STATIC
  attitude.cc
  controller_model.cc
  mjcf_error.cc
  mjcf_loader.cc
  model_geometry.cc
  mujoco_handles.cc
  mujoco_messages.cc
  plant.cc
  plant_linearisation.cc
  plant_perturbation.cc
  rotor_set.cc
)
target_link_libraries(hbird_plant PUBLIC hbird_scenario hbird_ilc mujoco::mujoco)
target_compile_options(hbird_plant PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::plant (hbirdConfig.cmake), headers under include/hbird/plant.
hbird_install_part(plant HEADERS
  attitude.h
  controller_model.h
  mjcf_loader.h
  model_geometry.h
  model_names.h
  mujoco_handles.h
  mujoco_messages.h
  plant.h
  plant_linearisation.h
  rotor_set.h
)
