#pragma once
// EXPECT_THROW_MSG(stmt, Type, "fragment"): stmt throws Type and its message
// contains the fragment.
#include <string>

#include <gtest/gtest.h>

#define EXPECT_THROW_MSG(stmt, Type, fragment)                                                   \
  do {                                                                                           \
    bool thrown_ = false;                                                                        \
    try {                                                                                        \
      stmt;                                                                                      \
    } catch (const Type& e_) {                                                                   \
      thrown_ = true;                                                                            \
      EXPECT_NE(std::string(e_.what()).find(fragment), std::string::npos)                       \
          << "message: " << e_.what();                                                           \
    }                                                                                            \
    EXPECT_TRUE(thrown_) << #stmt " did not throw " #Type;                                       \
  } while (0)
