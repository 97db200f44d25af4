// ui.cpp - see ui.h. The only C++ of the viewer: Dear ImGui 1.86 from
// Debian (libimgui.a with its GLFW and OpenGL 3 backends). The panel reads
// the method table and the knob table through curvao.h only and edits the
// cao_desc with cao_knob_set, so its ranges are the library's.
#include "ui.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <cmath>
#include <cstdio>

bool ui_init(GLFWwindow *win)
{
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini in the user's cwd
    ImGui::StyleColorsDark();
    if (!ImGui_ImplGlfw_InitForOpenGL(win, true))
        return false;
    return ImGui_ImplOpenGL3_Init("#version 450 core");
}

void ui_shutdown(void)
{
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool ui_wants_mouse(void)
{
    return ImGui::GetIO().WantCaptureMouse;
}
bool ui_wants_keyboard(void)
{
    return ImGui::GetIO().WantCaptureKeyboard;
}

static bool set_knob(ui_model *m, cao_knob k, const char *text)
{
    char why[160];
    return cao_knob_set(&m->desc, k, text, why, sizeof why) == CAO_OK;
}

// One knob: a combo for enumerated knobs, a slider for numeric ones (with
// a checkbox for the special word, e.g. step=auto).
static bool knob_widget(ui_model *m, cao_knob k)
{
    const cao_knob_info *ki = cao_knob_info_of(k);
    if (!ki)
        return false;
    cao_desc filled = m->desc;
    filled.radius = m->radius;
    filled = cao_desc_defaults(&filled);
    double v = cao_knob_get(&filled, k);
    char text[64];
    ImGui::PushID((int)k);
    bool changed = false;
    if (ki->names) {
        int n = 0;
        while (ki->names[n])
            n++;
        int cur = (int)v - 1;
        if (cur < 0 || cur >= n)
            cur = 0;
        if (ImGui::BeginCombo(ki->key, ki->names[cur])) {
            for (int i = 0; i < n; i++)
                if (ImGui::Selectable(ki->names[i], i == cur) && i != cur)
                    changed = set_knob(m, k, ki->names[i]);
            ImGui::EndCombo();
        }
    } else {
        bool special = ki->special_word && v == ki->special_value;
        if (ki->special_word) {
            bool s = special;
            if (ImGui::Checkbox(ki->special_word, &s) && s != special) {
                snprintf(text, sizeof text, "%g", ki->min > 1 ? ki->min : 1.0);
                changed = set_knob(m, k, s ? ki->special_word : text);
            }
            ImGui::SameLine();
        }
        if (!special) {
            double shown = v;
            if (ki->zero_stored_as != 0 && v == ki->zero_stored_as)
                shown = 0;
            double lo = ki->min, hi = ki->max;
            if (hi > 1e4) // unbounded: a range a slider can use
                hi = ki->is_integer ? 1000.0 : 4.0 * m->radius;
            if (ki->is_integer) {
                int iv = (int)shown;
                if (ImGui::SliderInt(ki->key, &iv, (int)lo, (int)hi)) {
                    snprintf(text, sizeof text, "%d", iv);
                    changed = set_knob(m, k, text);
                }
            } else {
                float fv = (float)shown;
                if (ImGui::SliderFloat(ki->key, &fv, (float)lo, (float)hi,
                                       "%.4f")) {
                    snprintf(text, sizeof text, "%.9g", (double)fv);
                    changed = set_knob(m, k, text);
                }
            }
        } else {
            ImGui::TextUnformatted(ki->key);
        }
    }
    if (ImGui::IsItemHovered() && ki->expected)
        ImGui::SetTooltip("%s: %s", ki->key, ki->expected);
    ImGui::PopID();
    return changed;
}

unsigned ui_frame(ui_model *m)
{
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    unsigned changed = 0;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("curvao");

    const cao_method_info *cur = cao_method_info_of(m->desc.method);
    if (ImGui::BeginCombo("method", cur ? cur->name : "?")) {
        for (int i = 1; i < CAO_METHOD_COUNT_; i++) {
            const cao_method_info *mi = cao_method_info_of((cao_method)i);
            if (!mi)
                continue;
            if (ImGui::Selectable(mi->name, mi == cur) && mi != cur) {
                cao_desc d = {};
                d.method = mi->method; // its knobs at their defaults
                m->desc = d;
                changed |= UI_CHANGED_METHOD;
            }
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("%s", mi->summary);
        }
        ImGui::EndCombo();
    }
    if (ImGui::SliderFloat("R", &m->radius, m->radius_lo, m->radius_hi, "%.4f",
                           ImGuiSliderFlags_Logarithmic))
        changed |= UI_CHANGED_RADIUS;
    cur = cao_method_info_of(m->desc.method);
    for (int k = 0; cur && k < CAO_KNOB_COUNT_; k++)
        if (cur->knobs & (1u << k))
            if (knob_widget(m, (cao_knob)k))
                changed |= UI_CHANGED_METHOD;

    ImGui::Separator();
    if (ImGui::RadioButton("shaded", m->display == UI_DISPLAY_SHADED)) {
        m->display = UI_DISPLAY_SHADED;
        changed |= UI_CHANGED_DISPLAY;
    }
    ImGui::SameLine();
    if (ImGui::RadioButton("AO only", m->display == UI_DISPLAY_AO)) {
        m->display = UI_DISPLAY_AO;
        changed |= UI_CHANGED_DISPLAY;
    }
    ImGui::Separator();
    ImGui::Text("AO pass %.2f ms (median, last 30)", m->ao_ms);
    ImGui::Text("%.1f fps   AO runs %d   G-buffer draws %d", m->fps, m->ao_runs,
                m->gbuf_runs);
    if (ImGui::Button("save (F12 / S)"))
        changed |= UI_SAVE;
    if (m->message && m->message[0])
        ImGui::TextWrapped("%s", m->message);
    ImGui::End();
    ImGui::Render();
    return changed;
}

void ui_draw(void)
{
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}
