# The dependencies of the library, shared by the build and by the installed package config.
# The public headers include PCL's common, search, kdtree, features and filters (PoissonDiskThinning
# is a pcl::FilterIndices, whose cloud output pcl_filters instantiates); only the sources read and
# write files with pcl_io, and only they smooth bare clouds with pcl_surface's moving least squares,
# so both are private and a consumer of the shared library does not need them (nor the VTK, OpenNI
# and libusb they pull in).
set(PCL_ISOMATCH_PCL_PUBLIC_COMPONENTS common search kdtree features filters)
set(PCL_ISOMATCH_PCL_COMPONENTS ${PCL_ISOMATCH_PCL_PUBLIC_COMPONENTS} io surface)

find_package(PCL 1.13 REQUIRED COMPONENTS ${PCL_ISOMATCH_PCL_COMPONENTS})
find_package(OpenMP REQUIRED COMPONENTS CXX)

function(pcl_isomatch_link_dependencies target)
  target_link_libraries(${target}
    PUBLIC pcl_common pcl_search pcl_kdtree pcl_features pcl_filters OpenMP::OpenMP_CXX
    PRIVATE pcl_io pcl_surface)
endfunction()
