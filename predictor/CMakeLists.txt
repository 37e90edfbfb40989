# predictor: the embeddable surrogate library. Links only Eigen, SUNDIALS and libm.

# The units and sign conventions header, shared by every part of the product (common/ uses it
# without depending on the predictor library).
add_library(suffusion_conventions INTERFACE)
add_library(suffusion::conventions ALIAS suffusion_conventions)
target_include_directories(suffusion_conventions INTERFACE include)

add_library(suffusion_predictor
  src/c_api.cpp
  src/critical_state.cpp
  src/critical_state_tensor.cpp
  src/drained_triaxial.cpp
  src/element_rk4.cpp
  src/element_model.cpp
  src/erosion_residual_fines.cpp
  src/erosion_thesis.cpp
  src/erosion_uzuoka.cpp
  src/gradient_schedule.cpp
  src/parameter_check.cpp
  src/permeability.cpp
)
add_library(suffusion::predictor ALIAS suffusion_predictor)
target_include_directories(suffusion_predictor PUBLIC include)
target_link_libraries(suffusion_predictor PUBLIC suffusion::conventions Eigen3::Eigen)
suffusion_warnings(suffusion_predictor)

# The CVODE reference integrator, kept out of the embeddable core.
add_library(suffusion_predictor_cvode src/element_cvode.cpp)
add_library(suffusion::predictor_cvode ALIAS suffusion_predictor_cvode)
target_link_libraries(suffusion_predictor_cvode
  PUBLIC suffusion::predictor
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixdense_shared)
suffusion_warnings(suffusion_predictor_cvode)
