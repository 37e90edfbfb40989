# monitor: the dam and tunnel monitor's own layer over the predictor: the input of sensor readings
# (lines from a file, a followed file or standard input; CSV or JSON lines parsed into SI values,
# each checked against its sensor's range; checks across readings).
add_library(suffusion_monitor
  src/line_source.cpp
  src/reading_parser.cpp
  src/reading_screen.cpp
)
add_library(suffusion::monitor ALIAS suffusion_monitor)
target_include_directories(suffusion_monitor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# common: the escaping of names in messages (printable, format_number).
target_link_libraries(suffusion_monitor PRIVATE suffusion::common)
suffusion_warnings(suffusion_monitor)
