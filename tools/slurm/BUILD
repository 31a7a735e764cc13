# tools/slurm/: a throw-away single-node Slurm cluster for the launcher's test
# (and for trying //experiments:slurm on one machine).
package(default_visibility = ["//visibility:public"])

exports_files(["local_cluster.sh"])
