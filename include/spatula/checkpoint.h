#ifndef spatula_checkpoint_h
#define spatula_checkpoint_h

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace dealii
{
  template <typename Number>
  class Vector;
}

namespace spatula
{
  /**
   * A checkpoint of a run: the stepping state that lets a resumed run go on
   * exactly as the uninterrupted one would have. The driver lists what it
   * holds once, in a function of a Checkpoint&, and the same list writes and
   * reads it, so the two cannot drift apart. The bytes are those of this
   * build on this machine; a checkpoint is for resuming, not for archiving.
   * The file holds its length and a CRC-32 of its contents: a damaged one is
   * refused before anything of it is used.
   */
  class Checkpoint
  {
  public:
    /// An empty checkpoint, to be filled by transfer() and written.
    Checkpoint() = default;

    /// The checkpoint in a file; InputError if it is missing or damaged.
    static Checkpoint read(const std::string &filename);

    /// Written to a temporary file and renamed into place: a run killed
    /// while it writes leaves the previous checkpoint whole.
    void write(const std::string &filename) const;

    bool loading() const
    {
      return reading;
    }

    /// Append the value, or, when loading, overwrite it with the next one.
    template <typename T>
    void transfer(T &value)
    {
      static_assert(std::is_trivially_copyable_v<T>, "only plain data is copied as bytes");
      bytes(&value, sizeof(T));
    }
    void transfer(std::string &s);
    void transfer(dealii::Vector<double> &v);
    template <typename A, typename B>
    void transfer(std::pair<A, B> &p)
    {
      transfer(p.first);
      transfer(p.second);
    }
    template <typename T>
    void transfer(std::vector<T> &v)
    {
      std::size_t n = v.size();
      transfer(n);
      if (reading)
        {
          require_bytes(n, std::is_trivially_copyable_v<T> ? sizeof(T) : 1);
          v.resize(n);
        }
      if constexpr (std::is_trivially_copyable_v<T>)
        bytes(v.data(), n * sizeof(T));
      else
        for (auto &x : v)
          transfer(x);
    }

  private:
    void bytes(void *data, std::size_t n);
    /// InputError unless n items of `size` bytes are left to read.
    void require_bytes(const std::size_t n, const std::size_t size) const;
    static std::uint32_t crc(const std::string &bytes);

    std::string buffer;
    std::size_t position = 0;
    bool        reading  = false;
    std::string filename;
  };

  /**
   * The scene of a checkpoint (the parameter JSON of summary.json) must be
   * the scene of the resumed run, Output aside. Throws InputError naming the
   * first entry that differs.
   */
  void require_same_scene(const std::string &checkpoint_json, const std::string &scene_json);
} // namespace spatula

#endif
