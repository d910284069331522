// The one exception guard: what each kind of exception becomes.
#include <new>
#include <stdexcept>

#include <gtest/gtest.h>

#include "shardkit/guard.h"

namespace shardkit {
namespace {

TEST(Guard, OutOfMemoryIsAResourceError) {
  Status s = guard("big.glb", "reading the mesh", []() -> Status { throw std::bad_alloc(); });
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::Resource);
  EXPECT_EQ(s.error().message, "big.glb: out of memory while reading the mesh");
}

TEST(Guard, AnExceptionIsInternalUnlessTheCallerSaysInput) {
  auto throws = []() -> Result<int> { throw std::runtime_error("bad\nthing"); };
  Result<int> ours = guard("", "cutting", throws);
  ASSERT_FALSE(ours.ok());
  EXPECT_EQ(ours.error().kind, ErrorKind::Internal);
  EXPECT_EQ(ours.error().message, "cutting failed: bad thing");  // one line
  Result<int> decoder = guard("a.exr", "reading EXR", throws, ErrorKind::Input);
  EXPECT_EQ(decoder.error().kind, ErrorKind::Input);
  EXPECT_EQ(decoder.error().message, "a.exr: reading EXR failed: bad thing");
}

TEST(Guard, AValueOrAnErrorPassesThrough) {
  EXPECT_EQ(*guard("x", "adding", []() -> Result<int> { return 42; }), 42);
  Result<int> error = guard("x", "adding", []() -> Result<int> { return input_error("x: no"); });
  EXPECT_EQ(error.error().message, "x: no");
}

}  // namespace
}  // namespace shardkit
