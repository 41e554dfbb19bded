# minibay-bart-car: generates Data/models/bart_car.glb from VTK geometry.
add_executable(minibay-bart-car MiniBayBartCar.cxx)
target_link_libraries(minibay-bart-car PRIVATE MiniBay::Models VTK::FiltersSources
  VTK::FiltersCore VTK::FiltersGeneral VTK::CommonTransforms VTK::CommonDataModel)
target_compile_options(minibay-bart-car PRIVATE ${MINIBAY_WARNING_FLAGS})
install(TARGETS minibay-bart-car RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
