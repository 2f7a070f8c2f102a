# The HTML report builder: reads result files (result.json, history.csv,
# optimize.json), model files and the paper's tables; writes one HTML file.
file(GLOB REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tensegrity_reports STATIC ${REPORT_SOURCES})
target_include_directories(tensegrity_reports PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tensegrity_reports PUBLIC tensegrity_solver nlohmann_json::nlohmann_json)
