#pragma once
namespace lampyris::app {
inline constexpr const char* kLampyrisVersion = "0.1.0";
}
