/* Test-only stand-in for Windows 10+'s bcryptprimitives.dll, which wine 8.0 lacks: Rust's
 * standard library imports ProcessPrng from it (for HashMap seeds). It forwards to
 * BCryptGenRandom. Built by tests/cross/run.sh next to master.exe; never shipped. */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    return BCryptGenRandom(NULL, data, (ULONG)len, BCRYPT_USE_SYSTEM_PREFERRED_RNG) == 0;
}
