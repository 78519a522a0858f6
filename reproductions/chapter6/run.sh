#!/usr/bin/env bash
# make reproduce-chapter6 [PROFILE=smoke|quick|thesis] [JOBS=n]: see ../reproduce_sweep.sh.
exec bash "$(dirname "$0")/../reproduce_sweep.sh" 6 "$@"
