// Uses the installed marea through its public headers only.
#include <marea/log.hpp>
#include <marea/version.hpp>

#include <cstdio>
#include <string>

int main() {
  int messages = 0;
  marea::Logger log([&](const marea::LogMessage&) { ++messages; });
  log.info("consumer.hello", "linked against marea");
  std::printf("marea %s, %d message(s)\n", marea::version_string(), messages);
  return messages == 1 ? 0 : 1;
}
