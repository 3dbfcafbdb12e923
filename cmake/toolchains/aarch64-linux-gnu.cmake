# Cross-building for the drone's computer (Jetson, Raspberry Pi class: aarch64) on an x86-64 Debian 12 with its
# cross toolchain (crossbuild-essential-arm64) and the arm64 -dev packages installed through multiarch
# (scripts/cross_build.sh). Libraries come from /usr/lib/aarch64-linux-gnu; programs run at build time (protoc)
# are the machine's own; tests run under qemu-user-static.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64-static)
# pkg-config (FindOpenSSL, under Fast DDS's config) would otherwise name the machine's own x86-64 libraries.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig)
