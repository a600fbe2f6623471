#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <spatula/output.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <sstream>

namespace spatula
{
  using namespace dealii;

  namespace
  {
    std::string number(const double x)
    {
      if (!std::isfinite(x))
        return "null";
      std::ostringstream s;
      s << std::setprecision(12) << x;
      return s.str();
    }

    std::string quoted(const std::string &text)
    {
      std::string s = "\"";
      for (const char c : text)
        {
          if (c == '"' || c == '\\')
            s += '\\';
          if (c == '\n')
            s += "\\n";
          else
            s += c;
        }
      return s + "\"";
    }

    std::string point_json(const StepRecord &r)
    {
      std::ostringstream s;
      s << "{\"step\": " << r.step << ", \"ubar_nm\": " << number(r.ubar)
        << ", \"theta_sh_deg\": " << number(r.theta_sh)
        << ", \"alpha_deg\": " << number(r.alpha) << ", \"F_res_nN\": " << number(r.F_res)
        << ", \"F_T_nN\": " << number(r.F_T) << ", \"F_N_nN\": " << number(r.F_N)
        << ", \"Pi_int_aJ\": " << number(r.Pi_int) << ", \"Pi_a_aJ\": " << number(r.Pi_a)
        << ", \"uPx_nm\": " << number(r.uPx)
        << ", \"contact_length_nm\": " << number(r.contact_length) << "}";
      return s.str();
    }

    /// Cauchy stress of the plane-strain neo-Hookean bulk, and J.
    class StressPostprocessor : public DataPostprocessor<2>
    {
    public:
      explicit StressPostprocessor(const NeoHookean<2> &material)
        : material(material)
      {}

      void evaluate_vector_field(const DataPostprocessorInputs::Vector<2> &in,
                                 std::vector<Vector<double>> &out) const override
      {
        for (unsigned int q = 0; q < in.solution_gradients.size(); ++q)
          {
            Tensor<2, 2> F = unit_symmetric_tensor<2>();
            for (unsigned int i = 0; i < 2; ++i)
              F[i] += in.solution_gradients[q][i];
            const Tensor<2, 2> s   = material.cauchy(F);
            const double       szz = material.out_of_plane_cauchy(F);
            out[q](0) = s[0][0];
            out[q](1) = s[1][1];
            out[q](2) = s[0][1];
            out[q](3) = szz;
            out[q](4) = std::sqrt(0.5 * ((s[0][0] - s[1][1]) * (s[0][0] - s[1][1]) +
                                         (s[1][1] - szz) * (s[1][1] - szz) +
                                         (szz - s[0][0]) * (szz - s[0][0])) +
                                  3. * s[0][1] * s[0][1]);
            out[q](5) = determinant(F);
          }
      }

      std::vector<std::string> get_names() const override
      {
        return {"sigma_xx_GPa", "sigma_yy_GPa", "sigma_xy_GPa", "sigma_zz_GPa",
                "von_Mises_GPa", "J"};
      }

      UpdateFlags get_needed_update_flags() const override
      {
        return update_gradients;
      }

    private:
      const NeoHookean<2> &material;
    };

    std::string padded(const unsigned int step)
    {
      std::ostringstream s;
      s << std::setw(5) << std::setfill('0') << step;
      return s.str();
    }
  } // namespace

  HistoryWriter::HistoryWriter(const std::string &filename)
    : out(filename)
  {
    if (!out)
      throw std::runtime_error("cannot write " + filename);
    out << "step,ubar_nm,theta_sh_deg,F_T_nN,F_N_nN,F_res_nN,alpha_deg,Pi_int_aJ,"
           "Pi_a_aJ,D_fric_aJ,W_ext_aJ,uPx_nm,contact_length_nm,slip_fraction,"
           "newton_iterations,step_size_nm,Pi_t_aJ,W_visc_aJ,F_pad_T_nN,F_pad_N_nN,"
           "step_cuts,jump,W_mesh_aJ,n_dofs\n";
    out << std::flush;
  }

  void HistoryWriter::write(const StepRecord &r)
  {
    out << r.step << ',' << std::setprecision(12) << r.ubar << ',' << r.theta_sh << ','
        << r.F_T << ',' << r.F_N << ',' << r.F_res << ',' << r.alpha << ',' << r.Pi_int
        << ',' << r.Pi_a << ',' << r.D_fric << ',' << r.W_ext << ',' << r.uPx << ','
        << r.contact_length << ',' << r.slip_fraction << ',' << r.newton_iterations << ','
        << r.step_size << ',' << r.Pi_t << ',' << r.W_visc << ',' << r.F_pad_T << ','
        << r.F_pad_N << ',' << r.step_cuts << ',' << (r.jump ? 1 : 0) << ',' << r.W_mesh << ','
        << r.n_dofs << '\n'
        << std::flush;
  }

  void print_step(const StepRecord &r, const bool rotating)
  {
    std::cout << "step " << std::setw(5) << r.step << std::fixed << std::setprecision(4);
    if (rotating)
      std::cout << "  theta_sh " << std::setw(9) << r.theta_sh << " deg";
    else
      std::cout << "  ubar " << std::setw(10) << r.ubar << " nm";
    std::cout << "  alpha " << std::setw(8) << r.alpha << " deg"
              << "  F_res " << std::setw(10) << r.F_res << " nN"
              << "  newton " << std::setw(2) << r.newton_iterations << "  step "
              << std::setprecision(6) << r.step_size << (r.jump ? "  (jump)" : "")
              << std::defaultfloat << std::endl;
  }

  void print_jump(const Jump &j)
  {
    const bool in_rotation = j.theta_sh > 0 && j.ubar == 0;
    std::cout << "      "
              << (j.detached        ? "snap-off" :
                  j.limit_point()   ? "jump" :
                                      "solver failure passed")
              << " at " << (in_rotation ? "theta_sh " : "ubar ")
              << (in_rotation ? j.theta_sh : j.ubar) << ": released " << j.energy_released
              << " aJ (viscous work " << j.viscous_work << " aJ, " << j.pseudo_steps
              << " pseudo-time steps); eigenvalue ratio before it " << j.eigenvalue_ratio
              << std::endl;
  }

  void print_summary(const RunSummary &s, const bool timings, const std::string &directory)
  {
    const auto &ev = s.events;
    std::cout << "\nstatus: " << s.status;
    if (!s.message.empty())
      std::cout << " (" << s.message << ")";
    std::cout << "\n";
    const std::pair<const char *, const std::optional<StepRecord> *> points[] = {
      {"b (peeling starts)", &ev.b},
      {"c (max F_res)", &ev.c},
      {"d (last attached)", &ev.d},
      {"e (detached)", &ev.e}};
    for (const auto &[name, p] : points)
      if (*p)
        std::cout << "  " << std::left << std::setw(20) << name << std::right << "  ubar "
                  << std::setw(10) << (*p)->ubar << " nm  alpha " << std::setw(10)
                  << (*p)->alpha << " deg  F_res " << std::setw(10) << (*p)->F_res << " nN\n";
    if (ev.d)
      std::cout << "  alpha* = " << std::setprecision(8) << ev.alpha_star
                << " deg (change against the previous final step " << ev.alpha_star_change
                << " deg; eigenvalue ratio at d " << ev.eigenvalue_ratio_at_d << ")\n"
                << std::setprecision(6);
    const auto n_limit = std::count_if(s.jumps.begin(), s.jumps.end(), [](const Jump &j) {
      return j.limit_point();
    });
    std::cout << "  steps " << s.n_steps << ", Newton iterations " << s.n_newton_iterations
              << " (+ " << s.n_failed_iterations << " in cut steps, "
              << s.n_continuation_iterations << " in continuation), step cuts "
              << s.n_step_cuts << ", jumps " << n_limit << " (+ " << s.jumps.size() - n_limit
              << " solver failures passed), dofs " << s.n_dofs << "\n"
              << "  energy balance error " << s.energy_balance_error << " of W_ext\n";
    if (timings)
      {
        std::cout << "  wall time " << s.wall_time << " s\n";
        for (const auto &t : s.timings)
          std::cout << "    " << std::left << std::setw(28) << t.section << std::right
                    << std::setw(10) << t.seconds << " s " << std::setw(8) << t.calls
                    << " calls\n";
      }
    std::cout << "  results in " << directory << std::endl;
  }

  void write_summary(const std::string &filename,
                     const RunSummary  &s,
                     const std::string &parameters_json)
  {
    std::ostringstream j;
    j << "{\n";
    j << "  \"status\": " << quoted(s.status) << ",\n";
    if (!s.message.empty())
      j << "  \"message\": " << quoted(s.message) << ",\n";
    const auto &ev = s.events;
    j << "  \"alpha_star_deg\": " << (ev.d ? number(ev.alpha_star) : "null") << ",\n";
    j << "  \"alpha_star_change_deg\": " << (ev.d ? number(ev.alpha_star_change) : "null")
      << ",\n";
    j << "  \"eigenvalue_ratio_at_d\": "
      << (ev.d ? number(ev.eigenvalue_ratio_at_d) : "null") << ",\n";
    j << "  \"points\": {";
    const std::pair<const char *, const std::optional<StepRecord> *> points[] = {
      {"b", &ev.b}, {"c", &ev.c}, {"d", &ev.d}, {"e", &ev.e}};
    bool first = true;
    for (const auto &[name, p] : points)
      if (*p)
        {
          j << (first ? "\n" : ",\n") << "    \"" << name << "\": " << point_json(**p);
          first = false;
        }
    j << (first ? "},\n" : "\n  },\n");
    j << "  \"Pi_a0_aJ\": " << number(s.Pi_a0) << ",\n";
    j << "  \"F_res_max_nN\": " << number(s.F_res_max) << ",\n";
    j << "  \"F_T_max_nN\": " << number(s.F_T_max) << ",\n";
    j << "  \"F_N_max_nN\": " << number(s.F_N_max) << ",\n";
    j << "  \"n_steps\": " << s.n_steps << ",\n";
    j << "  \"n_newton_iterations\": " << s.n_newton_iterations << ",\n";
    j << "  \"n_step_cuts\": " << s.n_step_cuts << ",\n";
    j << "  \"n_failed_iterations\": " << s.n_failed_iterations << ",\n";
    j << "  \"n_continuation_iterations\": " << s.n_continuation_iterations << ",\n";
    const auto n_limit = std::count_if(s.jumps.begin(), s.jumps.end(), [](const Jump &J) {
      return J.limit_point();
    });
    j << "  \"n_jumps\": " << n_limit << ",\n";
    j << "  \"n_traversed_failures\": " << s.jumps.size() - n_limit << ",\n";
    j << "  \"jumps\": [";
    for (unsigned int i = 0; i < s.jumps.size(); ++i)
      {
        const Jump &J = s.jumps[i];
        j << (i ? ",\n" : "\n") << "    {\"ubar_nm\": " << number(J.ubar)
          << ", \"theta_sh_deg\": " << number(J.theta_sh)
          << ", \"energy_released_aJ\": " << number(J.energy_released)
          << ", \"viscous_work_aJ\": " << number(J.viscous_work)
          << ", \"adhesion_energy_change_aJ\": " << number(J.adhesion_energy_change)
          << ", \"pseudo_steps\": " << J.pseudo_steps
          << ", \"eigenvalue_ratio\": " << number(J.eigenvalue_ratio)
          << ", \"limit_point\": " << (J.limit_point() ? "true" : "false")
          << ", \"detached\": " << (J.detached ? "true" : "false") << "}";
      }
    j << (s.jumps.empty() ? "],\n" : "\n  ],\n");
    j << "  \"energy_balance_error\": " << number(s.energy_balance_error) << ",\n";
    j << "  \"n_dofs\": " << s.n_dofs << ",\n";
    j << "  \"n_mesh_changes\": " << s.n_mesh_changes << ",\n";
    j << "  \"wall_time_s\": " << number(s.wall_time) << ",\n";
    j << "  \"timings\": {";
    for (unsigned int i = 0; i < s.timings.size(); ++i)
      j << (i ? ",\n" : "\n") << "    " << quoted(s.timings[i].section)
        << ": {\"wall_time_s\": " << number(s.timings[i].seconds)
        << ", \"calls\": " << s.timings[i].calls << "}";
    j << (s.timings.empty() ? "},\n" : "\n  },\n");
    j << "  \"parameters\": " << (parameters_json.empty() ? "{}" : parameters_json) << "\n";
    j << "}\n";

    const std::string tmp = filename + ".tmp";
    {
      std::ofstream out(tmp);
      out << j.str();
      out.flush();
      if (!out)
        throw std::runtime_error("cannot write " + tmp);
    }
    if (std::rename(tmp.c_str(), filename.c_str()) != 0)
      throw std::runtime_error("cannot rename " + tmp + " to " + filename);
  }

  VtuWriter::VtuWriter(const std::string &directory)
    : directory(directory)
  {}

  void VtuWriter::write(const unsigned int     step,
                        const double           ubar,
                        const Discretisation<2> &disc,
                        const NeoHookean<2>   &material,
                        const Vector<double>  &u,
                        const PadField        &pad)
  {
    const std::string solution_file = "solution-" + padded(step) + ".vtu";
    const std::string pad_file      = "pad-" + padded(step) + ".vtu";

    {
      DataOut<2> data_out;
      data_out.attach_dof_handler(disc.dof_handler);
      const std::vector<std::string> names(2, "displacement_nm");
      const std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(2, DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(u, names, DataOut<2>::type_dof_data, interpretation);
      StressPostprocessor stress(material);
      data_out.add_data_vector(u, stress);
      data_out.build_patches(disc.fe.degree);
      DataOutBase::VtkFlags flags(ubar, step);
      data_out.set_flags(flags);
      std::ofstream out(directory + "/" + solution_file);
      data_out.write_vtu(out);
    }

    {
      // The pad as one polyline through its contact points, ordered by X.
      std::vector<unsigned int> order(pad.x.size());
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](const unsigned a, const unsigned b) {
        return disc.pad.X[a][0] < disc.pad.X[b][0];
      });
      std::ofstream out(directory + "/" + pad_file);
      out << std::setprecision(10);
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
             "version=\"0.1\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
          << "<Piece NumberOfPoints=\"" << order.size() << "\" NumberOfCells=\"1\">\n"
          << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
             "format=\"ascii\">\n";
      for (const auto q : order)
        out << pad.x[q][0] << ' ' << pad.x[q][1] << " 0\n";
      out << "</DataArray></Points>\n<Cells>\n"
          << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (unsigned int i = 0; i < order.size(); ++i)
        out << i << ' ';
      out << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
             "format=\"ascii\">"
          << order.size() << "</DataArray>\n"
          << "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">4</DataArray>\n"
          << "</Cells>\n<PointData Scalars=\"gap_nm\">\n";
      const auto array = [&](const char *name, const auto &value) {
        out << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
        for (const auto q : order)
          out << value(q) << '\n';
        out << "</DataArray>\n";
      };
      array("X_nm", [&](unsigned q) { return disc.pad.X[q][0]; });
      array("gap_nm", [&](unsigned q) { return pad.x[q][1]; });
      for (const auto &[name, values] : pad.fields)
        array(name.c_str(), [&](unsigned q) { return values[q]; });
      out << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    }

    records.emplace_back(step, solution_file);
    std::sort(records.begin(), records.end());
    std::ofstream pvd(directory + "/solution.pvd");
    pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
           "byte_order=\"LittleEndian\">\n<Collection>\n";
    for (const auto &[s, file] : records)
      {
        pvd << "  <DataSet timestep=\"" << s << "\" group=\"\" part=\"0\" file=\"" << file
            << "\"/>\n";
        pvd << "  <DataSet timestep=\"" << s << "\" group=\"\" part=\"1\" file=\"pad-"
            << padded(s) << ".vtu\"/>\n";
      }
    pvd << "</Collection>\n</VTKFile>\n";
  }
} // namespace spatula
