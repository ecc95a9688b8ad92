file(GLOB FARLAB_SIM_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(sim STATIC ${FARLAB_SIM_SOURCES})
farlab_defaults(sim)
target_link_libraries(sim PUBLIC fmt::fmt nlohmann_json::nlohmann_json PkgConfig::FARLAB_SLEEF)
