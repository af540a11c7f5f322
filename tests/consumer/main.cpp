// Uses the installed headers and the compiled part; prints what the test checks.
#include <fetrans/fetrans.hpp>

#include <iostream>

int main() {
  try {
    throw fetrans::ParseError("take.c3d", fetrans::ParseError::ByteOffset{512}, "bad magic");
  } catch (const fetrans::Error& e) {
    fetrans::RandomStream stream(7, {1, 2});
    std::cout << "fetrans " << fetrans::version() << " | " << e.what() << " | "
              << stream() << "\n";
  }
  return 0;
}
