# The library's facade, interlock/interlock.h: everything a program needs.
interlock_module(interlock SOURCES src/interlock.cpp PUBLIC interlock::pipeline PRIVATE interlock::io)
