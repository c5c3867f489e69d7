# The two commands of the README. Both install what is missing (Debian 12,
# as root), configure a Release build in build/, and build.
BUILD ?= build
JOBS  ?= $(shell nproc)

.PHONY: deps configure build demo test bench clean

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	bash scripts/demo.sh $(BUILD)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	bash bench/run.sh $(BUILD)

clean:
	rm -rf $(BUILD)

# Optional: angle of repose vs LIGGGHTS 3.8 (needs `apt-get install liggghts`; not part of `test`).
.PHONY: liggghts-compare
liggghts-compare: build
	bash scripts/repose_vs_liggghts.sh $(BUILD) $(BUILD)/repose_vs_liggghts
