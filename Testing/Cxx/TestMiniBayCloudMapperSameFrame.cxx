// SPDX-License-Identifier: BSD-3-Clause
// A cloud frame depends only on what is drawn, not on how many times the view
// was rendered before (ParaView renders a view several times before a
// screenshot, `minibay render` once: both must get the same pixels).
//
// With the default settings (dithering on, AutoAdvanceDither on), at a coarse
// step where the dither is plain to see, in both lighting modes:
// - rendering the same view 4 times gives 4 identical images (0 pixels differ);
// - another camera changes the picture, and the first camera again gives the
//   first image exactly;
// - the same with ReductionFactor 2 (the offscreen layer, no accumulation);
// - DitherFrame still moves the pattern (another index, other pixels; the
//   index back, the first image);
// - with Accumulate (minibay view's still frames) the n-th frame of an average
//   takes dither index n − 1, so the average refines from frame to frame; a
//   camera move starts it again at DitherFrame and the same number of still
//   frames gives the same image again.
#include "MiniBayCloudTestGrid.h"
#include "MiniBayTestUtilities.h"

#include <vtkCamera.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtk_glew.h>

#include <iostream>

namespace
{
// Pixels whose largest channel difference is not 0.
size_t Differing(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  if (a.size() != b.size())
  {
    return a.size() / 3;
  }
  size_t n = 0;
  for (size_t i = 0; i < a.size() / 3; ++i)
  {
    n += minibay_test::PixelDiff(a, b, i) > 0 ? 1 : 0;
  }
  return n;
}

struct Scene
{
  vtkNew<vtkMiniBayCloudMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkCamera> Front; // the view compared
  vtkNew<vtkCamera> Side;  // somewhere else

  Scene()
  {
    this->Mapper->SetInputData(minibay_test::MakeCloudGrid(48, 1.0));
    this->Mapper->SetStepFraction(0.2); // ten steps across: the dither shows
    this->Volume->SetMapper(this->Mapper);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0.36, 0.58, 0.85);
    minibay_test::AddSun(this->Renderer, 1.0, -0.3, 0.6);
    this->Window->SetMultiSamples(0);
    this->Window->OffScreenRenderingOn();
    this->Window->SetSize(160, 120);
    this->Window->AddRenderer(this->Renderer);
    this->Front->SetPosition(0, -3.2, 0.5);
    this->Front->SetFocalPoint(0, 0, 0);
    this->Front->SetViewUp(0, 0, 1);
    this->Front->SetClippingRange(0.5, 6.0);
    this->Side->DeepCopy(this->Front);
    this->Side->Azimuth(25.0);
    this->Renderer->SetActiveCamera(this->Front);
  }

  std::vector<unsigned char> Draw(vtkCamera* camera)
  {
    this->Renderer->SetActiveCamera(camera);
    this->Window->Render();
    return minibay_test::ReadPixels(this->Window);
  }
};

// Renders of the front view, repeated and after a visit to the side view, are
// the first render's pixels.
int CheckRepeatable(Scene& s, const char* what)
{
  const std::vector<unsigned char> first = s.Draw(s.Front);
  size_t worst = 0;
  for (int i = 0; i < 3; ++i)
  {
    worst = std::max(worst, Differing(s.Draw(s.Front), first));
  }
  const size_t moved = Differing(s.Draw(s.Side), first);
  const size_t back = Differing(s.Draw(s.Front), first);
  std::cout << what << ": pixels differing from the first render, rendered again (worst of 3) "
            << worst << ", after the side view " << back << "; the side view differs in "
            << moved << "; dither index " << s.Mapper->GetDrawnDitherFrame() << "\n";
  MINIBAY_CHECK(worst == 0);
  MINIBAY_CHECK(back == 0);
  MINIBAY_CHECK(moved > 1000);
  MINIBAY_CHECK(s.Mapper->GetDrawnDitherFrame() == s.Mapper->GetDitherFrame());
  return EXIT_SUCCESS;
}

// DitherFrame is the pattern's index: another one moves it, the same one restores it.
int CheckDitherFrame(Scene& s)
{
  const std::vector<unsigned char> first = s.Draw(s.Front);
  s.Mapper->SetDitherFrame(1);
  const size_t other = Differing(s.Draw(s.Front), first);
  s.Mapper->SetDitherFrame(0);
  const size_t again = Differing(s.Draw(s.Front), first);
  std::cout << "dither index 1: " << other << " pixels differ from index 0; index 0 again: "
            << again << "\n";
  MINIBAY_CHECK(other > 500);
  MINIBAY_CHECK(again == 0);
  return EXIT_SUCCESS;
}

// Accumulation: frame n of a still average takes index n - 1; a move starts at 0 again.
int CheckAccumulation(Scene& s)
{
  s.Mapper->AccumulateOn();
  s.Mapper->ResetAccumulation();
  const std::vector<unsigned char> one = s.Draw(s.Front);
  MINIBAY_CHECK(s.Mapper->GetDrawnDitherFrame() == 0);
  const std::vector<unsigned char> two = s.Draw(s.Front);
  MINIBAY_CHECK(s.Mapper->GetDrawnDitherFrame() == 1 && s.Mapper->GetAccumulatedFrames() == 2);
  std::vector<unsigned char> eight;
  for (int i = 2; i < 8; ++i)
  {
    eight = s.Draw(s.Front);
  }
  MINIBAY_CHECK(s.Mapper->GetDrawnDitherFrame() == 7 && s.Mapper->GetAccumulatedFrames() == 8);
  const size_t refined = Differing(two, one);
  s.Draw(s.Side);
  MINIBAY_CHECK(s.Mapper->GetDrawnDitherFrame() == 0 && s.Mapper->GetAccumulatedFrames() == 1);
  const size_t restart = Differing(s.Draw(s.Front), one);
  std::vector<unsigned char> again;
  for (int i = 1; i < 8; ++i)
  {
    again = s.Draw(s.Front);
  }
  const size_t repeat = Differing(again, eight);
  std::cout << "accumulation: frame 2 differs from frame 1 in " << refined
            << " pixels; after a move, frame 1 differs from the first frame 1 in " << restart
            << ", frame 8 from the first frame 8 in " << repeat << "\n";
  MINIBAY_CHECK(refined > 500);
  MINIBAY_CHECK(restart == 0);
  MINIBAY_CHECK(repeat == 0);
  s.Mapper->AccumulateOff();
  return EXIT_SUCCESS;
}
}

int TestMiniBayCloudMapperSameFrame(int, char*[])
{
  Scene s;
  MINIBAY_CHECK(s.Mapper->GetDithering() && s.Mapper->GetAutoAdvanceDither());
  for (int mode : { vtkMiniBayCloudMapper::DensityDrop, vtkMiniBayCloudMapper::PhysicallyBased })
  {
    s.Mapper->SetLightingMode(mode);
    const char* name = mode == vtkMiniBayCloudMapper::DensityDrop ? "density drop" : "physically based";
    std::cout << name << "\n";
    MINIBAY_CHECK(CheckRepeatable(s, "  full resolution") == EXIT_SUCCESS);
    s.Mapper->SetReductionFactor(2);
    MINIBAY_CHECK(CheckRepeatable(s, "  half resolution") == EXIT_SUCCESS);
    s.Mapper->SetReductionFactor(1);
  }
  MINIBAY_CHECK(CheckDitherFrame(s) == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckAccumulation(s) == EXIT_SUCCESS);
  MINIBAY_CHECK(s.Mapper->GetDitherFrame() == 0);
  MINIBAY_CHECK(glGetError() == GL_NO_ERROR);
  return EXIT_SUCCESS;
}
