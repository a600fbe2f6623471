#include <deal.II/lac/vector.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <spatula/checkpoint.h>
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
    const std::string magic = "spatula checkpoint 2\n";

    std::map<std::string, std::string> entries(const std::string &json)
    {
      boost::property_tree::ptree tree;
      std::istringstream          in(json);
      boost::property_tree::read_json(in, tree);
      std::map<std::string, std::string> flat;
      for (const auto &[section, content] : tree)
        if (section != "Output")
          for (const auto &[entry, value] : content)
            flat[section + "/" + entry] = value.data();
      return flat;
    }
  } // namespace

  Checkpoint Checkpoint::read(const std::string &filename)
  {
    std::ifstream in(filename, std::ios::binary);
    if (!in)
      throw InputError("--resume: no checkpoint '" + filename +
                       "' (is Output/Checkpoint interval > 0 and did the run get "
                       "that far?); allowed: an output directory with a checkpoint");
    Checkpoint c;
    c.buffer.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    c.reading  = true;
    c.filename = filename;
    if (c.buffer.compare(0, magic.size(), magic) != 0)
      throw InputError("--resume: '" + filename + "' is not a checkpoint of this version of spatula");
    c.position = magic.size();
    return c;
  }

  void Checkpoint::write(const std::string &name) const
  {
    const std::string temporary = name + ".part";
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      out << magic;
      out.write(buffer.data(), buffer.size());
      out.flush();
      if (!out)
        throw std::runtime_error("cannot write the checkpoint '" + temporary + "'");
    }
    if (std::rename(temporary.c_str(), name.c_str()) != 0)
      throw std::runtime_error("cannot rename the checkpoint '" + temporary + "'");
  }

  void Checkpoint::bytes(void *data, const std::size_t n)
  {
    if (!reading)
      {
        buffer.append(static_cast<const char *>(data), n);
        return;
      }
    if (position + n > buffer.size())
      throw InputError("--resume: the checkpoint '" + filename + "' is truncated");
    std::memcpy(data, buffer.data() + position, n);
    position += n;
  }

  void Checkpoint::transfer(std::string &s)
  {
    std::size_t n = s.size();
    transfer(n);
    if (reading)
      {
        if (position + n > buffer.size())
          throw InputError("--resume: the checkpoint '" + filename + "' is truncated");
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
      v.reinit(n);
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
        if (before != value)
          throw InputError("--resume: entry '" + entry + "' = " + value +
                           " differs from the checkpoint's " + before +
                           "; allowed: the scene of the checkpointed run (only Output "
                           "entries may change)");
      }
  }
} // namespace spatula
