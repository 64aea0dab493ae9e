<library path="lib/libkitchen_rgbd_nodelets">
  <class name="kitchen_rgbd/DecodeImage" type="kitchen_rgbd::DecodeImage" base_class_type="nodelet::Nodelet">
    <description>Decodes sensor_msgs/CompressedImage (PNG 16-bit depth, JPEG/PNG colour) on ~input into sensor_msgs/Image on ~output, keeping the header; an image over ~max_pixels (cfg/DecodeImage.cfg) is dropped. Subscribes ~input only while ~output has a subscriber.</description>
  </class>
</library>
