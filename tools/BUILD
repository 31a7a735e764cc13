# The analysis tools' own tests (the tools are scripts run from the
# workspace; see the README).
sh_test(
    name = "clean_success_bound_test",
    srcs = ["test/clean_success_bound_test.sh"],
    data = [
        "clean_success_bound.py",
        "test/clean_success_bound_test.py",
    ],
)

sh_test(
    name = "collision_sources_test",
    srcs = ["test/collision_sources_test.sh"],
    data = [
        "collision_sources.py",
        "test/collision_sources_test.py",
    ],
)
