# formats/: readers of the file formats users bring (ROS map_server maps,
# arena-tools scenarios), one per format, a floor below sim/ and planning/
# so that both read files the same way. Depends on core/ only.
package(default_visibility = ["//visibility:public"])

cc_library(
    name = "ros_map",
    srcs = ["ros_map.cc"],
    hdrs = ["ros_map.h"],
    deps = [
        "//core:file_io",
        "//core:occupancy_grid",
        "//core:status_macros",
        "//third_party:absl",
        "//third_party:png",
        "//third_party:stb",
        "//third_party:yaml_cpp",
    ],
)

cc_library(
    name = "arena_scenario",
    srcs = ["arena_scenario.cc"],
    hdrs = ["arena_scenario.h"],
    deps = [
        "//core:file_io",
        "//core:geometry",
        "//core:status_macros",
        "//third_party:absl",
        "//third_party:nlohmann_json",
    ],
)

cc_test(
    name = "ros_map_test",
    srcs = ["test/ros_map_test.cc"],
    data = ["//data:arena_eval"],
    deps = [
        ":ros_map",
        "//third_party:gtest_main",
        "//third_party:png",
    ],
)
