# A third-party plugin, built only against the exported StackOfTasks package:
#   cmake -S tests/example_plugin -B /tmp/example -DStackOfTasks_DIR=<build or install>/...
cmake_minimum_required(VERSION 3.25)
project(SotExamplePlugin LANGUAGES CXX)
find_package(StackOfTasks REQUIRED)
sot_plugin(sot-example SOURCES greeter.cc)
