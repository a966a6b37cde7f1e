/* write_fault.c -- an LD_PRELOAD shim for the output tests: makes write(2)
 * to regular files fail, or the process die, once a given number of bytes
 * has been written, as a full disk or a kill mid-write would.
 *
 *   MAREA_FAULT_ENOSPC_AFTER=N  write() fails with ENOSPC once N bytes went out
 *   MAREA_FAULT_KILL_AFTER=N    the process raises SIGKILL at that point
 *
 * Only regular files count (stdout and stderr pass untouched). */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

static long long written;

static long long limit_of(const char* name) {
  const char* v = getenv(name);
  return v ? atoll(v) : -1;
}

ssize_t write(int fd, const void* buf, size_t count) {
  static ssize_t (*real_write)(int, const void*, size_t);
  if (!real_write) real_write = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  struct stat st;
  if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    const long long enospc = limit_of("MAREA_FAULT_ENOSPC_AFTER"), kill_at = limit_of("MAREA_FAULT_KILL_AFTER");
    const long long limit = enospc >= 0 ? enospc : kill_at;
    if (limit >= 0 && written + (long long)count > limit) {
      /* Write what still fits, as a file system filling up does. */
      const long long room = limit - written;
      if (room > 0) {
        const ssize_t n = real_write(fd, buf, (size_t)room);
        if (n > 0) written += n;
        return n;
      }
      if (kill_at >= 0) raise(SIGKILL);
      errno = ENOSPC;
      return -1;
    }
    const ssize_t n = real_write(fd, buf, count);
    if (n > 0) written += n;
    return n;
  }
  return real_write(fd, buf, count);
}
