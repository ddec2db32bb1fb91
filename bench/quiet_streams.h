// While alive, std::cout and std::cerr write nowhere: a reproduction's tables and progress
// lines would bury the benchmark's own table.
#pragma once

#include <iostream>
#include <streambuf>

namespace sinew::bench {

class QuietStreams {
 public:
  QuietStreams() : out_(std::cout.rdbuf(&null_)), err_(std::cerr.rdbuf(&null_)) {}
  ~QuietStreams() {
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
  }
  QuietStreams(const QuietStreams&) = delete;
  QuietStreams& operator=(const QuietStreams&) = delete;

 private:
  class Null : public std::streambuf {
   protected:
    int_type overflow(int_type c) override { return traits_type::not_eof(c); }
  };
  Null null_;
  std::streambuf* out_;
  std::streambuf* err_;
};

}  // namespace sinew::bench
