#!/usr/bin/env bash
# Bazel's workspace status command (.bazelrc): the revision binaries are
# built from, stamped into experiments:git_revision (STABLE_ keys: a new
# commit, or a tree turning dirty, rebuilds what embeds them).
rev=$(git rev-parse HEAD 2>/dev/null || echo unknown)
dirty=0
if [[ -n "$(git status --porcelain 2>/dev/null | head -1)" ]]; then dirty=1; fi
echo "STABLE_GIT_COMMIT ${rev}"
echo "STABLE_GIT_DIRTY ${dirty}"
