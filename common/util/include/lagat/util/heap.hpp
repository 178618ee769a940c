#pragma once
// The process's heap, as the operating system sees it.

namespace lagat {

// Hands the allocator's free pages back to the system (glibc: malloc_trim), in every
// thread's arena; a no-op elsewhere. Worth it after a large structure that a thread
// will not rebuild soon is freed (a LaCAM* graph): otherwise its pages stay resident in
// that thread's arena, where another thread's next graph cannot reuse them.
void release_free_heap();

}  // namespace lagat
