# Data files shipped with the repository.
# arena_eval/: the original All-in-One evaluation maps, scenarios and
# published results (see arena_eval/README.md for provenance).
# stress/: the hard indoor scenes of this project (stress/README.md), made by
# stress/make_scenes.py.
package(default_visibility = ["//visibility:public"])

filegroup(
    name = "arena_eval",
    srcs = glob(["arena_eval/**"]),
)

exports_files(glob(["arena_eval/**"]))

filegroup(
    name = "stress",
    srcs = glob(["stress/maps/**", "stress/scenarios/**"]),
)
