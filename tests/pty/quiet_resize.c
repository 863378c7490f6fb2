/* quiet_resize ROWS COLS CMD [ARG...] - run CMD on a pseudo-terminal of its
 * own, as big as this one, relaying the keys to it and its output back; on
 * SIGUSR1 that terminal becomes ROWS x COLS without a SIGWINCH (it is no
 * process's controlling terminal, so the kernel has no process group to
 * tell).  This is what a lost SIGWINCH looks like to CMD: a terminal whose
 * size changed unannounced.  The exit status is CMD's.  (A test helper of
 * tests/pty/resize_unseen.sh.) */
#define _XOPEN_SOURCE 700
#define _DEFAULT_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

static volatile sig_atomic_t resize_now;

static void on_usr1(int sig)
{
	(void)sig;
	resize_now = 1;
}

static int copy(int from, int to)
{
	char buf[4096];
	ssize_t n = read(from, buf, sizeof buf);
	if (n <= 0)
		return -1;
	for (ssize_t off = 0; off < n;) {
		ssize_t w = write(to, buf + off, (size_t)(n - off));
		if (w < 0 && errno == EINTR)
			continue;
		if (w < 0)
			return -1;
		off += w;
	}
	return 0;
}

int main(int argc, char **argv)
{
	struct winsize ws = { .ws_row = 24, .ws_col = 80 }, quiet;
	struct termios saved, raw;
	struct sigaction sa = { .sa_handler = on_usr1 };
	int have_tio, master, status = 1;
	pid_t pid;

	if (argc < 4) {
		fprintf(stderr, "usage: quiet_resize ROWS COLS CMD [ARG...]\n");
		return 2;
	}
	quiet = (struct winsize){ .ws_row = (unsigned short)atoi(argv[1]), .ws_col = (unsigned short)atoi(argv[2]) };
	ioctl(0, TIOCGWINSZ, &ws);
	master = posix_openpt(O_RDWR | O_NOCTTY);
	if (master < 0 || grantpt(master) || unlockpt(master) || ioctl(master, TIOCSWINSZ, &ws)) {
		perror("quiet_resize: a pseudo-terminal");
		return 2;
	}
	pid = fork();
	if (pid < 0)
		return 2;
	if (pid == 0) {
		/* O_NOCTTY: the child stays in this session, whose terminal is ours */
		int slave = open(ptsname(master), O_RDWR | O_NOCTTY);
		if (slave < 0)
			_exit(127);
		dup2(slave, 0);
		dup2(slave, 1);
		dup2(slave, 2);
		if (slave > 2)
			close(slave);
		close(master);
		execvp(argv[3], argv + 3);
		_exit(127);
	}
	sigemptyset(&sa.sa_mask);
	sigaction(SIGUSR1, &sa, NULL);
	have_tio = tcgetattr(0, &saved) == 0;
	if (have_tio) {
		raw = saved;
		cfmakeraw(&raw);
		tcsetattr(0, TCSANOW, &raw);
	}
	for (int in = 0;;) {
		/* (in: stdin, until it hangs up; poll ignores a negative fd) */
		struct pollfd p[2] = { { .fd = in, .events = POLLIN }, { .fd = master, .events = POLLIN } };
		int r = poll(p, 2, 100);
		if (resize_now) {
			resize_now = 0;
			ioctl(master, TIOCSWINSZ, &quiet);
		}
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0)
			break;
		if ((p[1].revents & (POLLIN | POLLHUP | POLLERR)) && copy(master, 1))
			break; /* the child closed its terminal: it ended */
		if ((p[0].revents & POLLIN) && copy(0, master))
			in = -1; /* no more keys: the output is still relayed */
		else if (p[0].revents & (POLLHUP | POLLERR | POLLNVAL))
			in = -1;
		if (waitpid(pid, &status, WNOHANG) == pid) {
			while (poll(p + 1, 1, 0) > 0 && !copy(master, 1))
				;
			pid = 0;
			break;
		}
	}
	if (pid > 0)
		waitpid(pid, &status, 0);
	if (have_tio)
		tcsetattr(0, TCSANOW, &saved);
	return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
