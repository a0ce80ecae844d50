# A firmware application built against the installed Arborist firmware SDK (README.md):
#   cmake -S . -B build -DCMAKE_TOOLCHAIN_FILE=<sdk>/share/arborist-sdk/toolchain.cmake
cmake_minimum_required(VERSION 3.22)
project(arborist_app LANGUAGES C CXX ASM)

find_package(ArboristSDK 0.1 REQUIRED)

add_executable(app main.cpp)
# build/app.elf (+ app.map, app.dis, image check); options: RUNTIME semihost, TRAP, OPT -Og.
arborist_sdk_firmware(app)
