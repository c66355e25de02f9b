#pragma once
// Heap allocations made through operator new since the program started (every form of
// operator new is replaced in allocation_counter.cpp). Link that file to use it.
long allocation_count();
