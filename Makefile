# The two set-up commands of the README: `make run` (default scene) and `make test` (whole suite).
# Each installs missing Debian packages, configures and builds in Release, then runs.
BUILD ?= build
SCENE ?= scenes/quick.toml
JOBS ?= $(shell nproc)

.PHONY: setup build run test clean

setup:
	@scripts/setup.sh

$(BUILD)/build.ninja: CMakeLists.txt | setup
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: setup $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

run: build
	$(BUILD)/thicken run $(SCENE)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j 1

clean:
	rm -rf $(BUILD)
