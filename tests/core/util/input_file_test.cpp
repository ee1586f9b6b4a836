// Tests of core/util/input_file.cpp: only a regular file is read, whole, up to the size cap; a
// FIFO, a socket, a device (/dev/zero) or a folder is refused in words before it is opened,
// so a FIFO cannot block.

#include "core/util/input_file.h"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <string>

#include <gtest/gtest.h>

#include "core/util/input_error.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

class InputFile : public ::testing::Test {
 protected:
  InputFile() : dir_(fs::temp_directory_path() / ("nudge-input-file-" + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~InputFile() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  /// The message ReadTextInput throws for `file`; a failure when it reads it.
  static std::string Refusal(const fs::path& file, std::uintmax_t cap = kMaxTextInputBytes) {
    try {
      ReadTextInput(file, "scene file", cap);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file.string());
      return e.message();
    }
    ADD_FAILURE() << file << " was read";
    return "";
  }

  fs::path dir_;
};

TEST_F(InputFile, ReadsARegularFileByteForByte) {
  const std::string bytes("a: 1\r\n\0b\xff", 9);
  std::ofstream(dir_ / "scene.yaml", std::ios::binary) << bytes;
  EXPECT_EQ(ReadTextInput(dir_ / "scene.yaml", "scene file"), bytes);
  // Up to the cap exactly; a symlink to a regular file is that file.
  EXPECT_EQ(ReadTextInput(dir_ / "scene.yaml", "scene file", 9), bytes);
  fs::create_symlink(dir_ / "scene.yaml", dir_ / "link.yaml");
  EXPECT_EQ(ReadTextInput(dir_ / "link.yaml", "scene file"), bytes);
}

TEST_F(InputFile, RefusesAFileAboveTheCapNamingItsSize) {
  std::ofstream(dir_ / "big.yaml") << std::string(101, 'x');
  EXPECT_EQ(Refusal(dir_ / "big.yaml", 100),
            "cannot read scene file: it holds 101 bytes, more than the 100 bytes a scene file may hold");
  // 64 MiB and one byte, sparse: refused from its size, before a byte is read.
  const fs::path huge = dir_ / "huge.yaml";
  std::ofstream(huge).close();
  fs::resize_file(huge, kMaxTextInputBytes + 1);
  EXPECT_EQ(Refusal(huge), "cannot read scene file: it holds 67108865 bytes, more than the 64 MiB a "
                           "scene file may hold");
}

TEST_F(InputFile, RefusesWhatIsNotARegularFile) {
  EXPECT_EQ(Refusal(dir_), "cannot read scene file: it is a folder, not a regular file");
  EXPECT_EQ(Refusal("/dev/zero"), "cannot read scene file: it is a character device, not a regular file");
  fs::create_symlink("/dev/zero", dir_ / "zero.yaml");
  EXPECT_EQ(Refusal(dir_ / "zero.yaml"),
            "cannot read scene file: it is a character device, not a regular file");
  EXPECT_EQ(Refusal(dir_ / "absent.yaml"), "cannot read scene file: No such file or directory");

  const fs::path socket_path = dir_ / "socket.yaml";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(socket_path.string().size(), sizeof address.sun_path);
  std::strcpy(address.sun_path, socket_path.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  EXPECT_EQ(Refusal(socket_path), "cannot read scene file: it is a socket, not a regular file");
  ::close(fd);
}

TEST_F(InputFile, RefusesAFifoWithoutBlockingOnIt) {
  const fs::path fifo = dir_ / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opening a FIFO for reading waits for a writer: the refusal must come without one.
  auto refusal = std::async(std::launch::async, [&] { return Refusal(fifo); });
  if (refusal.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
    const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // lets the reader go
    ADD_FAILURE() << "ReadTextInput blocked on a FIFO";
    refusal.wait();
    if (writer >= 0) ::close(writer);
    return;
  }
  EXPECT_EQ(refusal.get(), "cannot read scene file: it is a FIFO (named pipe), not a regular file");
}

}  // namespace
}  // namespace nudge
