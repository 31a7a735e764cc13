package(default_visibility = ["//visibility:public"])

cc_library(
    name = "field_checks",
    hdrs = ["field_checks.h"],
    deps = ["//third_party:absl"],
)

cc_library(
    name = "blockage_memory",
    srcs = ["blockage_memory.cc"],
    hdrs = ["blockage_memory.h"],
    deps = [
        ":field_checks",
        "//core:geometry",
        "//core:scan",
        "//perception:costmap",
        "//perception:perception_config_cc_proto",
        "//planning/global:global_planner_config_cc_proto",
        "//third_party:absl",
    ],
)

cc_library(
    name = "passage",
    srcs = ["passage.cc"],
    hdrs = ["passage.h"],
    deps = [
        "//core:geometry",
        "//perception:costmap",
    ],
)

cc_library(
    name = "door_wait",
    srcs = ["door_wait.cc"],
    hdrs = ["door_wait.h"],
    deps = [
        ":field_checks",
        ":passage",
        "//core:geometry",
        "//perception:costmap",
        "//planning/global:global_planner_config_cc_proto",
        "//third_party:absl",
    ],
)

cc_library(
    name = "space_time",
    srcs = ["space_time.cc"],
    hdrs = ["space_time.h"],
    deps = [
        ":field_checks",
        ":passage",
        "//core:geometry",
        "//perception:costmap",
        "//planning/global:global_planner_config_cc_proto",
        "//planning/local/common:people_prediction",
        "//third_party:absl",
    ],
)

cc_library(
    name = "give_way",
    srcs = ["give_way.cc"],
    hdrs = ["give_way.h"],
    deps = [
        ":field_checks",
        ":passage",
        "//core:geometry",
        "//perception:costmap",
        "//planning/global:global_planner_config_cc_proto",
        "//third_party:absl",
    ],
)

cc_library(
    name = "navigation_stack",
    srcs = ["navigation_stack.cc"],
    hdrs = ["navigation_stack.h"],
    deps = [
        ":blockage_memory",
        ":door_wait",
        ":field_checks",
        ":give_way",
        ":space_time",
        "//core:geometry",
        "//core:scan",
        "//core:status_macros",
        "//perception:costmap",
        "//perception:dynamic_scan",
        "//perception:localizer",
        "//perception:perception_config_cc_proto",
        "//perception:static_scan_renderer",
        "//planning/global:global_plan_scheduler",
        "//planning/global:global_planner_config_cc_proto",
        "//planning/local:local_planner",
        "//third_party:absl",
    ],
)

cc_library(
    name = "corridor_room",
    testonly = True,
    hdrs = ["test/corridor_room.h"],
    deps = ["//core:occupancy_grid"],
)

cc_test(
    name = "blockage_memory_test",
    srcs = ["test/blockage_memory_test.cc"],
    deps = [
        ":blockage_memory",
        ":corridor_room",
        "//planning/global:global_planner",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "stuck_recovery_test",
    srcs = ["test/stuck_recovery_test.cc"],
    deps = [
        ":corridor_room",
        ":navigation_stack",
        "//planning/global:global_planner",
        "//third_party:gtest_main",
    ],
)

cc_library(
    name = "two_rooms",
    testonly = True,
    hdrs = ["test/two_rooms.h"],
    deps = [
        "//core:geometry",
        "//core:occupancy_grid",
    ],
)

cc_test(
    name = "door_wait_test",
    srcs = ["test/door_wait_test.cc"],
    deps = [
        ":door_wait",
        ":two_rooms",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "space_time_test",
    srcs = ["test/space_time_test.cc"],
    deps = [
        ":space_time",
        ":two_rooms",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "give_way_test",
    srcs = ["test/give_way_test.cc"],
    deps = [
        ":give_way",
        "//third_party:gtest_main",
    ],
)
