# perception/: what the robot knows about its surroundings, as values:
# the inflated costmap, the static scan rendered from the known map, the
# dynamic scan (sensor minus static) and the localized pose. No MuJoCo.
package(default_visibility = ["//visibility:public"])

proto_library(
    name = "perception_config_proto",
    srcs = ["perception_config.proto"],
)

cc_proto_library(
    name = "perception_config_cc_proto",
    deps = [":perception_config_proto"],
)

cc_library(
    name = "costmap",
    srcs = ["costmap.cc"],
    hdrs = ["costmap.h"],
    deps = [
        "//core:distance_transform",
        ":perception_config_cc_proto",
        "//core:geometry",
        "//core:occupancy_grid",
        "//third_party:absl",
    ],
)

cc_library(
    name = "static_scan_renderer",
    srcs = ["static_scan_renderer.cc"],
    hdrs = ["static_scan_renderer.h"],
    deps = [
        ":perception_config_cc_proto",
        "//core:geometry",
        "//core:occupancy_grid",
        "//core:scan",
        "//third_party:absl",
    ],
)

cc_library(
    name = "dynamic_scan",
    srcs = ["dynamic_scan.cc"],
    hdrs = ["dynamic_scan.h"],
    deps = [
        ":perception_config_cc_proto",
        "//core:scan",
        "//third_party:absl",
    ],
)

cc_library(
    name = "localizer",
    srcs = ["localizer.cc"],
    hdrs = ["localizer.h"],
    deps = [
        ":perception_config_cc_proto",
        "//core:geometry",
        "//third_party:absl",
    ],
)

# Everything above, for users that want the whole floor.
cc_library(
    name = "perception",
    deps = [
        ":costmap",
        ":dynamic_scan",
        ":localizer",
        ":static_scan_renderer",
    ],
)

cc_test(
    name = "costmap_test",
    srcs = ["test/costmap_test.cc"],
    deps = [
        ":costmap",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "static_scan_renderer_test",
    srcs = ["test/static_scan_renderer_test.cc"],
    deps = [
        ":static_scan_renderer",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "dynamic_scan_test",
    srcs = ["test/dynamic_scan_test.cc"],
    deps = [
        ":dynamic_scan",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "localizer_test",
    srcs = ["test/localizer_test.cc"],
    deps = [
        ":localizer",
        "//third_party:gtest_main",
    ],
)
