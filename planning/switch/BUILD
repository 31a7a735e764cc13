# planning/switch/: the All-in-One switching planner, the PlannerSwitch
# interface and registry, the switch observation, and the switches that
# need no simulator (fixed, random, rule). The oracle lives in episode/,
# the learned switch in learning/.
package(default_visibility = ["//visibility:public"])

proto_library(
    name = "planner_switch_config_proto",
    srcs = ["planner_switch_config.proto"],
    deps = ["//learning/switch:learned_switch_config_proto"],
)

cc_proto_library(
    name = "planner_switch_config_cc_proto",
    deps = [":planner_switch_config_proto"],
)

cc_library(
    name = "world_lookahead",
    hdrs = ["world_lookahead.h"],
    deps = [
        "//core:geometry",
        "//planning/local:local_planner",
        "//third_party:absl",
    ],
)

cc_library(
    name = "switch_observation",
    srcs = ["switch_observation.cc"],
    hdrs = ["switch_observation.h"],
    deps = [
        "//core:geometry",
        "//core:scan",
        "//planning/local:local_planner",
    ],
)

cc_library(
    name = "planner_switch",
    srcs = ["planner_switch.cc"],
    hdrs = ["planner_switch.h"],
    deps = [
        ":planner_switch_config_cc_proto",
        ":switch_observation",
        "//core:kind_registry",
        "//planning/local:local_planner",
        "//third_party:absl",
    ],
)

# The training environment's switch (its choice is set from outside).
cc_library(
    name = "commanded_switch",
    hdrs = ["commanded_switch.h"],
    deps = [":planner_switch"],
)

cc_library(
    name = "fixed_switch",
    srcs = ["fixed_switch.cc"],
    alwayslink = True,
    deps = [
        ":planner_switch",
        "//core:status_macros",
        "//third_party:absl",
    ],
)

cc_library(
    name = "random_switch",
    srcs = ["random_switch.cc"],
    alwayslink = True,
    deps = [
        ":planner_switch",
        "//third_party:absl",
    ],
)

cc_library(
    name = "rule_switch",
    srcs = ["rule_switch.cc"],
    alwayslink = True,
    deps = [
        ":planner_switch",
        "//core:status_macros",
        "//third_party:absl",
    ],
)

cc_library(
    name = "switching_planner",
    srcs = ["switching_planner.cc"],
    hdrs = ["switching_planner.h"],
    alwayslink = True,
    deps = [
        ":planner_switch",
        ":switch_observation",
        "//core:status_macros",
        "//perception:dynamic_scan",
        "//perception:perception_config_cc_proto",
        "//perception:static_scan_renderer",
        "//planning/local:local_planner",
        "//planning/local:local_planner_registry",
        "//proto:local_planner_config_cc_proto",
        "//third_party:absl",
    ],
)

# The switching planner with every switch that needs no simulator.
cc_library(
    name = "switch",
    deps = [
        ":fixed_switch",
        ":random_switch",
        ":rule_switch",
        ":switching_planner",
    ],
)

cc_test(
    name = "rule_switch_test",
    srcs = ["test/rule_switch_test.cc"],
    deps = [
        ":planner_switch",
        ":rule_switch",
        "//proto:text_spec",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "switching_planner_test",
    srcs = ["test/switching_planner_test.cc"],
    deps = [
        ":switch",
        "//planning/local:local_planner_registry",
        "//planning/local/lattice:lattice_planner",
        "//planning/local/straight_line:straight_line_planner",
        "//planning/local/test_support:planner_scene",
        "//proto:text_spec",
        "//third_party:gtest_main",
    ],
)
