#pragma once
// Heap allocations since the program started, counted at the malloc level: malloc, calloc,
// realloc, aligned_alloc and posix_memalign called from our objects and static libraries (the
// engine, the viewer, Eigen's inline allocator, the tests, Dear ImGui through the allocator the
// viewer tests give it), and every form of operator new. Link it with tdbn_count_allocations()
// (tests/CMakeLists.txt), which adds the --wrap linker options. Not seen: allocations made inside
// other shared system libraries (the GL driver).
long allocation_count();
