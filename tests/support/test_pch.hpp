// tests/support/test_pch.hpp -- the headers nearly every test parses, precompiled
// once (tests/CMakeLists.txt, MAREA_PRECOMPILED_HEADERS) and reused by every
// test target. Only third-party and standard headers: a change to marea's own
// headers must rebuild only the tests that include them.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <vector>
