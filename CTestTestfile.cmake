# Lets `ctest` run from the repository root after `make verilate`.
subdirs("build")
