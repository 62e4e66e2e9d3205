#pragma once
// NonCopyable<Derived>: the one way an engine interface says "not copyable,
// not movable". Inherit it privately:
//
//     class Graph : private NonCopyable<Graph> { ... };
//
// Interfaces are used through references and pointers; copying one would slice
// it. The base deletes copy construction and copy assignment (which also
// suppresses the implicit moves) and adds nothing else: it is empty, and
// its destructor is protected and non-virtual, so it costs no space and no
// call. The template parameter gives every interface its own base type, so a
// class implementing two interfaces (a grid that is both a Graph and a
// Projection2D) has two distinct empty bases: no ambiguity, and the empty-base
// optimisation applies to both.

namespace mrmha {

template <class Derived>
class NonCopyable {
 public:
  NonCopyable(const NonCopyable&) = delete;
  NonCopyable& operator=(const NonCopyable&) = delete;

 protected:
  NonCopyable() = default;
  ~NonCopyable() = default;
};

}  // namespace mrmha
