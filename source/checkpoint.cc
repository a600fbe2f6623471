#include <deal.II/lac/vector.h>

#include <boost/crc.hpp>
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <spatula/checkpoint.h>
#include <spatula/strings.h>
#include <spatula/file_output.h>
#include <spatula/parameters.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace spatula
{
  namespace
  {
    // Changes whenever the layout of a checkpoint does.
    const std::string magic = "spatula checkpoint 7\n";

    std::map<std::string, std::string> entries(const std::string &json)
    {
      // An Output/Directory that is not UTF-8 would stop the JSON parser;
      // Output is not compared.
      boost::property_tree::ptree tree;
      std::istringstream          in(valid_utf8(json));
      boost::property_tree::read_json(in, tree);
      std::map<std::string, std::string> flat;
      for (const auto &[section, content] : tree)
        if (section != "Output")
          for (const auto &[entry, value] : content)
            flat[section + "/" + entry] = value.data();
      return flat;
    }

    /// The same number however it is written (30 and 30.0), else the same text.
    bool same_value(const std::string &a, const std::string &b)
    {
      const auto number = [](const std::string &s, double &x) {
        char *end = nullptr;
        x         = std::strtod(s.c_str(), &end);
        return end != s.c_str() && *end == '\0';
      };
      double x, y;
      return number(a, x) && number(b, y) ? x == y : a == b;
    }
  } // namespace

  Checkpoint Checkpoint::read(const std::string &filename)
  {
    std::ifstream in(filename, std::ios::binary);
    if (!in)
      throw InputError("--resume: no checkpoint '" + filename +
                       "' (is Output/Checkpoint interval > 0 and did the run get "
                       "that far?); allowed: an output directory with a checkpoint");
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto damaged = [&](const std::string &why) {
      return InputError("--resume: the checkpoint '" + filename + "' is damaged (" + why +
                        "); allowed: a checkpoint this version of spatula wrote, as it wrote it");
    };
    if (file.compare(0, magic.size(), magic) != 0)
      throw InputError("--resume: '" + filename + "' is not a checkpoint of this version of spatula");
    std::uint64_t length   = 0;
    std::uint32_t checksum = 0;
    const std::size_t head = magic.size() + sizeof(length) + sizeof(checksum);
    if (file.size() < head)
      throw damaged("truncated");
    std::memcpy(&length, file.data() + magic.size(), sizeof(length));
    std::memcpy(&checksum, file.data() + magic.size() + sizeof(length), sizeof(checksum));
    if (length != file.size() - head)
      throw damaged(file.size() - head < length ? "truncated" : "longer than written");
    Checkpoint c;
    c.buffer.assign(file, head, std::string::npos);
    if (crc(c.buffer) != checksum)
      throw damaged("its checksum does not match its contents");
    c.reading  = true;
    c.filename = filename;
    return c;
  }

  void Checkpoint::write(const std::string &name) const
  {
    const std::uint64_t length   = buffer.size();
    const std::uint32_t checksum = crc(buffer);
    std::string         file     = magic;
    file.append(reinterpret_cast<const char *>(&length), sizeof(length));
    file.append(reinterpret_cast<const char *>(&checksum), sizeof(checksum));
    file += buffer;
    write_atomically(name, file);
  }

  std::uint32_t Checkpoint::crc(const std::string &bytes)
  {
    boost::crc_32_type c;
    c.process_bytes(bytes.data(), bytes.size());
    return c.checksum();
  }

  void Checkpoint::require_bytes(const std::size_t n, const std::size_t size) const
  {
    // Checked before anything is allocated, and without overflow: a damaged
    // length must not resize a vector.
    if (size > 0 && n > (buffer.size() - position) / size)
      throw InputError("--resume: the checkpoint '" + filename +
                       "' is damaged (a length runs past its end)");
  }

  void Checkpoint::bytes(void *data, const std::size_t n)
  {
    if (!reading)
      {
        buffer.append(static_cast<const char *>(data), n);
        return;
      }
    require_bytes(n, 1);
    std::memcpy(data, buffer.data() + position, n);
    position += n;
  }

  void Checkpoint::transfer(std::string &s)
  {
    std::size_t n = s.size();
    transfer(n);
    if (reading)
      {
        require_bytes(n, 1);
        s.assign(buffer, position, n);
        position += n;
      }
    else
      buffer += s;
  }

  void Checkpoint::transfer(dealii::Vector<double> &v)
  {
    std::size_t n = v.size();
    transfer(n);
    if (reading)
      {
        require_bytes(n, sizeof(double));
        v.reinit(n);
      }
    if (n > 0)
      bytes(v.begin(), n * sizeof(double));
  }

  void require_same_scene(const std::string &checkpoint_json, const std::string &scene_json)
  {
    const auto then = entries(checkpoint_json), now = entries(scene_json);
    for (const auto &[entry, value] : now)
      {
        const auto it = then.find(entry);
        const std::string before = it == then.end() ? "(absent)" : it->second;
        if (!same_value(before, value))
          throw InputError("--resume: entry '" + entry + "' = " + value +
                           " differs from the checkpoint's " + before +
                           "; allowed: the scene of the checkpointed run (only Output "
                           "entries may change)");
      }
  }
} // namespace spatula
