# core/: value types shared by all floors. Eigen and abseil only.
package(default_visibility = ["//visibility:public"])

cc_library(
    name = "kind_registry",
    hdrs = ["kind_registry.h"],
)

cc_library(
    name = "status_macros",
    hdrs = ["status_macros.h"],
    deps = ["//third_party:absl"],
)

cc_library(
    name = "geometry",
    hdrs = ["geometry.h"],
    deps = ["@eigen"],
)

cc_library(
    name = "robot_model",
    hdrs = ["robot_model.h"],
)

cc_library(
    name = "occupancy_grid",
    hdrs = ["occupancy_grid.h"],
    deps = [":geometry"],
)

# mallopt and OPENBLAS_NUM_THREADS for the binaries that run loops.
cc_library(
    name = "process_setup",
    srcs = ["process_setup.cc"],
    hdrs = ["process_setup.h"],
)

# A long run's progress on stderr: in place on a terminal, lines in a log.
cc_library(
    name = "progress_line",
    srcs = ["progress_line.cc"],
    hdrs = ["progress_line.h"],
)

cc_library(
    name = "scan",
    hdrs = ["scan.h"],
)

cc_library(
    name = "core",
    deps = [
        ":geometry",
        ":occupancy_grid",
        ":robot_model",
        ":scan",
        ":status_macros",
    ],
)

cc_test(
    name = "geometry_test",
    srcs = ["test/geometry_test.cc"],
    deps = [
        ":geometry",
        ":occupancy_grid",
        ":status_macros",
        "//third_party:gtest_main",
    ],
)

cc_library(
    name = "file_io",
    srcs = ["file_io.cc"],
    hdrs = ["file_io.h"],
    deps = ["//third_party:absl"],
)

cc_test(
    name = "file_io_test",
    srcs = ["test/file_io_test.cc"],
    deps = [
        ":file_io",
        "//third_party:gtest_main",
    ],
)

cc_library(
    name = "distance_transform",
    srcs = ["distance_transform.cc"],
    hdrs = ["distance_transform.h"],
    deps = [":occupancy_grid"],
)
