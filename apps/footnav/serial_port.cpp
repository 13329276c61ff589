// Serial port set-up with termios: raw 8N1 at the requested rate (a USB-UART bridge such as
// the CP2102 or CH340 on the paper's kind of board behaves like any other tty).
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "stream_input.hpp"

namespace footnav::app {

namespace {

speed_t to_speed(int baud) {
  switch (baud) {
    case 1200: return B1200;
    case 2400: return B2400;
    case 4800: return B4800;
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 1500000: return B1500000;
    case 2000000: return B2000000;
    case 3000000: return B3000000;
    case 4000000: return B4000000;
    default: return B0;
  }
}

}  // namespace

bool is_termios_baud(int baud) { return to_speed(baud) != B0; }

int open_serial(const std::string& device, int baud, std::string* error) {
  const int fd = ::open(device.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *error = device + ": cannot open (" + std::strerror(errno) + ")";
    return -1;
  }
  if (!::isatty(fd)) return fd;  // a FIFO or a file: nothing to set
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    *error = device + ": cannot read the terminal settings (" + std::strerror(errno) + ")";
    ::close(fd);
    return -1;
  }
  ::cfmakeraw(&tio);                  // no echo, no line editing, 8 bits, no parity
  tio.c_cflag |= CLOCAL | CREAD;      // ignore modem lines, enable the receiver
  tio.c_cflag &= ~tcflag_t(CSTOPB);   // one stop bit
  tio.c_cflag &= ~tcflag_t(CRTSCTS);  // no hardware flow control
  tio.c_iflag &= ~tcflag_t(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;  // poll() waits; read() returns what is there
  tio.c_cc[VTIME] = 0;
  const speed_t speed = to_speed(baud);
  if (speed == B0 || ::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0) {
    *error = device + ": baud rate " + std::to_string(baud) + " is not one termios offers";
    ::close(fd);
    return -1;
  }
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    *error = device + ": cannot set the terminal raw (" + std::strerror(errno) + ")";
    ::close(fd);
    return -1;
  }
  ::tcflush(fd, TCIFLUSH);  // what the port buffered before we listened is stale
  return fd;
}

}  // namespace footnav::app
