// Whether this test binary is the sanitizer build's (AddressSanitizer: gcc defines
// __SANITIZE_ADDRESS__, clang answers __has_feature). A macro, for code that only exists there.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define SINEW_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SINEW_UNDER_ASAN 1
#endif
#endif
