/* A write fault injector for the app tests, in the style of SQLite's I/O-error tests: loaded with
 * LD_PRELOAD, it counts the writes a tool makes to regular files (its outputs; stderr is never
 * counted, so the tool can still say what went wrong) and, from the SHM_FAULT_AT-th one on, fails
 * every such write with ENOSPC, as a disk that has filled up does. With SHM_FAULT_COUNT=FILE it
 * writes the number of counted writes into FILE at exit, so a test can fail each write in turn.
 * Covers write, writev, pwrite and fwrite (libstdc++ streams, FFmpeg and our own writes use the
 * first ones; stdio from other libraries the last). */
#include <dlfcn.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

extern "C" {

static long g_count = 0;  /* counted writes so far */
static long g_fail_at = -1;

static void report(void) {
  const char* path = getenv("SHM_FAULT_COUNT");
  if (!path) return;
  FILE* f = fopen(path, "w");
  if (!f) return;
  fprintf(f, "%ld\n", g_count);
  fclose(f);
}

__attribute__((constructor)) static void init(void) {
  const char* at = getenv("SHM_FAULT_AT");
  if (at) g_fail_at = atol(at);
  atexit(report);
}

/* Whether this write to `fd` is one of the tool's outputs, counted and perhaps failed. */
static int faulted(int fd) {
  struct stat st;
  if (fd == 2 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return 0;
  ++g_count;
  return g_fail_at > 0 && g_count >= g_fail_at;
}

#define REAL(name) static const auto real = reinterpret_cast<decltype(&name)>(dlsym(RTLD_NEXT, #name))

ssize_t write(int fd, const void* buf, size_t n) {
  REAL(write);
  if (faulted(fd)) { errno = ENOSPC; return -1; }
  return real(fd, buf, n);
}

ssize_t writev(int fd, const struct iovec* iov, int n) {
  REAL(writev);
  if (faulted(fd)) { errno = ENOSPC; return -1; }
  return real(fd, iov, n);
}

ssize_t pwrite(int fd, const void* buf, size_t n, off_t off) {
  REAL(pwrite);
  if (faulted(fd)) { errno = ENOSPC; return -1; }
  return real(fd, buf, n, off);
}

ssize_t pwrite64(int fd, const void* buf, size_t n, off_t off) {
  REAL(pwrite64);
  if (faulted(fd)) { errno = ENOSPC; return -1; }
  return real(fd, buf, n, off);
}

size_t fwrite(const void* buf, size_t size, size_t n, FILE* f) {
  REAL(fwrite);
  if (f && faulted(fileno(f))) { errno = ENOSPC; return 0; }
  return real(buf, size, n, f);
}

}  // extern "C"
